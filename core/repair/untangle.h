#pragma once
// Untangling a planar triangle map: Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov,
// "Foldover-free maps in 50 lines of code", ACM TOG 40(4), 2021. Each triangle's Jacobian J
// (from its reference shape to the map) is scored by
//   f_eps(J) = (tr(J^T J) + lambda (det J^2 + 1)) / chi(det J, eps),
//   chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// which is finite for inverted triangles, so the minimization may start folded; eps shrinks
// from outer iteration to outer iteration and f_eps tends to a barrier that keeps det J > 0.
// A triangle whose map already equals its reference scores the minimum, so untouched parts
// stay put.
#include <functional>
#include <limits>
#include <vector>

#include "core/mesh/mesh.h"

namespace bfree {

struct UntangleProblem {
    RowMatrix3i F;                             // #T by 3 triangles, counter-clockwise when valid
    std::vector<Eigen::Matrix2d> ref_inverse;  // #T inverse of the reference edge matrix [r1-r0, r2-r0]
    Eigen::VectorXd weight;                    // #T reference area times the triangle's weight
    std::vector<char> free;                    // #X 1 where the vertex may move
};

struct UntangleParams {
    double lambda = 1.0;     // weight of the area term against the angle term
    // Outer iterations (eps updates) per untangling. A region that is still tangled after 25
    // is better served by the next, larger round (measured: elephant-with-holes 17.7 s -> 9.6 s
    // against 60, the other maps of README "Valid layouts" unchanged; at 12 man took 4.2 s
    // instead of 1.1 s).
    int max_outer = 25;
    // Upper bound of eps. The paper's first eps (near 1 for a badly inverted sliver) makes f_eps
    // almost blind to orientation, and a start that is nearly valid then folds further
    // (measured on bull: 9 faults became 18 in the next round; capped at 0.1 the map is valid
    // in 0.13 s, and man, lion, pig, head, mannequin-devil become valid too).
    double max_eps = 0.1;
    // Give up after this many outer iterations without fewer inverted triangles. (With the
    // quiet_* rule below an outer iteration that creeps takes 3 Newton steps instead of 20, so
    // these come sooner in time, not in eps updates.)
    int stall_rounds = 4;
    // Give up after `hopeless_after` outer iterations with more than `hopeless_inverted`
    // triangles still inverted: the caller's bound beyond which the result is of no use to it.
    int hopeless_after = 5;
    int hopeless_inverted = std::numeric_limits<int>::max();
    int polish_rounds = 3;  // outer iterations after all are positive, if the energy still falls
    int newton_iterations = 20;  // projected Newton steps per eps
    // Above the barrier, a Newton run also ends after `quiet_steps` steps in a row (not
    // counting its first) that lower f_eps by at most quiet_drop of it, with the same number
    // of triangles inverted and the smallest det J up by at most quiet_det of itself (or down):
    // a region that cannot untangle with its
    // rim fixed creeps so, and the eps update or the next, larger round is what moves it on
    // (0: off). Measured, 8 perturbed inputs each (README "Valid layouts"): head's first round
    // spent 80 of its 120 steps creeping, its repair 0.056 -> 0.041 s mean; elk 0.134 ->
    // 0.074 s; bull 0.59 -> 0.35 s and man 4.0 -> 3.2 s, as more of their runs stay local.
    int quiet_steps = 2;
    double quiet_drop = 1e-4;
    double quiet_det = 1e-3;
    // At the barrier, how many Newton steps in a row may reuse the last factored Hessian before
    // it is rebuilt (a step it gives must pass the line search within 3 halvings, else the
    // Hessian is rebuilt at once). The directions stay descent directions, as the factor is
    // positive definite; what changes is only where the minimisation goes on the way.
    int stale_steps = 0;
    // Threads for the per-triangle evaluations (results identical for any count). More than
    // one only where no other work shares the cores. Measured on lion's whole-chart solve
    // (15K triangles): 0.91-0.96 s -> 0.79 s with 2; the factorizations stay on one core.
    int threads = 1;
    // From this many rows on (2 per free vertex) the Newton systems are factored by CHOLMOD's
    // supernodal code, below by Eigen's simplicial LDL^T, which has no fixed cost per call.
    // Mean milliseconds per factorization, simplicial / CHOLMOD, over the repairs of man, bull,
    // elk, pig and mech-holes-shark: 0.06-0.08 / 0.11 at 512-1023 rows, 0.23-0.34 / 0.26-0.41
    // at 1024-2047, 0.74 / 0.43-0.75 at 2048-4095, 19.8 / 5.7 for mech-holes-shark's whole-chart
    // system (over 8K rows); that repair 0.96 -> 0.57 s, lion's 1.34 -> 0.99 s.
    int cholmod_min_rows = 8192;
    // Asked before each outer iteration; false stops at once (time limit, cancel).
    std::function<bool()> keep_going;
    // Asked with X (all rows) after each outer iteration; true ends the untangling there: the
    // caller's own test of success, e.g. a chart without faults while its scaffold still folds.
    std::function<bool(const RowMatrix2d&)> done;
    // The same, asked after each Newton step: for a caller whose test is cheap and whose steps
    // are not (SCAF's whole chart, which stops once it is as good as its input).
    std::function<bool(const RowMatrix2d&)> step_done;
    // When set, a Newton step is taken only to an X (all rows) it accepts, e.g. one without
    // boundary crossings; the start must be accepted too.
    std::function<bool(const RowMatrix2d&)> admissible;
    // When set, the largest fraction of a step D (#X by 2, zero on fixed rows) from X that
    // `admissible` could accept; the line search starts at 0.9 of it instead of a full step.
    std::function<double(const RowMatrix2d& X, const RowMatrix2d& D)> max_step;
};

struct UntangleResult {
    bool untangled = false;  // every triangle with a free vertex ends with det J > 0
    double min_det = 0.0;    // smallest det J over those triangles
    int outer_iterations = 0;  // eps values tried
    int inner_iterations = 0;  // Newton steps in all
    bool hopeless = false;     // given up by UntangleParams::hopeless_inverted
};

// Moves the free rows of X (#X by 2) so that every triangle touching one is positively oriented,
// as close to its reference shape as the rest allows. Fixed rows are not changed.
UntangleResult untangle(const UntangleProblem& problem, RowMatrix2d& X, const UntangleParams& params = {});

// f_eps(J) and, when dJ is given, its gradient with respect to J.
double untangle_density(const Eigen::Matrix2d& J, double lambda, double eps, Eigen::Matrix2d* dJ = nullptr);

// Hessian of f_eps in row-major vec(J) (4 by 4), in closed form; `project` clamps its negative
// eigenvalues (the positive semi-definite part Newton needs).
Eigen::Matrix4d untangle_density_hessian(const Eigen::Matrix2d& J, double lambda, double eps, bool project);

// sum over the triangles of weight * f_eps(J) at X (#X by 2).
double untangle_energy(const UntangleProblem& problem, const RowMatrix2d& X, double lambda, double eps);

// det of each triangle's Jacobian against its reference (#T).
Eigen::VectorXd jacobian_determinants(const UntangleProblem& problem, const RowMatrix2d& X);

}  // namespace bfree
