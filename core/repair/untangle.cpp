#include "core/repair/untangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <Eigen/SparseCholesky>

#include "core/solve/cholmod_settings.h"
#include "core/solve/supernodal_solve.h"

namespace bfree {
namespace {

// chi and its first two derivatives in D. For D < 0, D + sqrt(eps^2 + D^2) cancels; the
// product form eps^2 / (sqrt(eps^2 + D^2) - D) keeps full precision on inverted triangles.
struct Chi {
    double value, d1, d2;
};
Chi chi_of(double D, double eps) {
    const double root = std::sqrt(eps * eps + D * D);
    const double plus = D >= 0 ? D + root : eps * eps / (root - D);  // D + root, stably
    return {0.5 * plus, 0.5 * plus / root, 0.5 * eps * eps / (root * root * root)};
}
double chi(double D, double eps) { return chi_of(D, eps).value; }

Eigen::Matrix2d edges(const RowMatrix2d& X, const Eigen::Vector3i& t) {
    Eigen::Matrix2d E;
    E.col(0) = (X.row(t[1]) - X.row(t[0])).transpose();
    E.col(1) = (X.row(t[2]) - X.row(t[0])).transpose();
    return E;
}

// The variables are the free rows of X, packed two by two.
struct Packing {
    std::vector<int> index;  // #X variable slot, -1 for fixed rows
    std::vector<int> active;  // triangles with at least one free vertex
    int size = 0;
};

Packing pack(const UntangleProblem& p, int rows) {
    Packing k;
    k.index.assign(rows, -1);
    for (int v = 0; v < rows; ++v)
        if (p.free[v]) k.index[v] = k.size++;
    for (int t = 0; t < p.F.rows(); ++t)
        for (int c = 0; c < 3; ++c)
            if (p.free[p.F(t, c)]) {
                k.active.push_back(t);
                break;
            }
    return k;
}

}  // namespace

double untangle_density(const Eigen::Matrix2d& J, double lambda, double eps, Eigen::Matrix2d* dJ) {
    const double D = J.determinant();
    const Chi x = chi_of(D, eps);
    const double c = x.value;
    const double num = J.squaredNorm() + lambda * (D * D + 1.0);
    if (dJ) {
        Eigen::Matrix2d cof;  // d det / dJ
        cof << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
        *dJ = (2.0 * J + 2.0 * lambda * D * cof) / c - num / (c * c) * x.d1 * cof;
    }
    return num / c;
}

// f_eps is a function g(I2, I3) of I2 = |J|^2 and I3 = det J, so its Hessian has the analytic
// eigensystem of Smith, De Goes, Kim, "Analytic Eigensystems for Isotropic Distortion
// Energies", ACM TOG 2019: with J = U diag(s1, s2) V^T (U, V rotations, s2 signed), the twist
// and flip directions U [0 -1; 1 0] V^T / sqrt 2 and U [0 1; 1 0] V^T / sqrt 2 are eigenvectors
// with eigenvalues 2 g_2 + g_3 and 2 g_2 - g_3; the other two lie in the plane of D_i =
// U e_i e_i^T V^T and come from a 2x2 matrix. Clamping negative eigenvalues gives the projection
// onto the positive semi-definite cone (Teran et al. 2005).
// In 2D no SVD is needed: J = Q C + R A splits into its conformal part (C = U V^T a rotation) and
// its anticonformal part (A = U diag(1, -1) V^T a reflection), s1 = Q + R, s2 = Q - R,
// D_1,2 = (C +- A) / 2, twist = R90 C / sqrt 2, flip = R90 A / sqrt 2 (2D rotations commute).
// Measured on man's repair: the SVD-based version had a quarter of perf's samples.
Eigen::Matrix4d untangle_density_hessian(const Eigen::Matrix2d& J, double lambda, double eps, bool project) {
    const double p = 0.5 * (J(0, 0) + J(1, 1)), q = 0.5 * (J(1, 0) - J(0, 1));
    const double r = 0.5 * (J(0, 0) - J(1, 1)), t = 0.5 * (J(0, 1) + J(1, 0));
    const double Q = std::sqrt(p * p + q * q), R = std::sqrt(r * r + t * t);
    // With Q or R zero that plane is an eigenspace, and any unit direction in it will do.
    const Eigen::Vector4d C = Q > 0 ? Eigen::Vector4d(p / Q, -q / Q, q / Q, p / Q) : Eigen::Vector4d(1, 0, 0, 1);
    const Eigen::Vector4d A = R > 0 ? Eigen::Vector4d(r / R, t / R, t / R, -r / R) : Eigen::Vector4d(1, 0, 0, -1);
    const double h = std::sqrt(0.5);
    // R90 M for M = (m00, m01, m10, m11) row-major is (-m10, -m11, m00, m01).
    const Eigen::Vector4d twist = h * Eigen::Vector4d(-C[2], -C[3], C[0], C[1]);
    const Eigen::Vector4d flip = h * Eigen::Vector4d(-A[2], -A[3], A[0], A[1]);
    const Eigen::Vector4d d1 = 0.5 * (C + A), d2 = 0.5 * (C - A);
    const double s1 = Q + R, s2 = Q - R, D = J.determinant();
    const Chi x = chi_of(D, eps);
    const double c = x.value, c1 = x.d1, c2 = x.d2;
    const double num = s1 * s1 + s2 * s2 + lambda * (D * D + 1.0), num3 = 2.0 * lambda * D;
    const double g2 = 1.0 / c, g3 = num3 / c - num * c1 / (c * c);
    const double g23 = -c1 / (c * c);
    const double g33 = 2.0 * lambda / c - 2.0 * num3 * c1 / (c * c) - num * c2 / (c * c) + 2.0 * num * c1 * c1 / (c * c * c);
    // The scaling plane, coordinates (a, b) of a D_1 + b D_2: grad I2 = 2 (s1, s2),
    // grad I3 = (s2, s1), Hessian of I3 = [0 1; 1 0].
    const double e0 = 2.0 * s1, e1 = 2.0 * s2, f0 = s2, f1 = s1;  // grad I2, grad I3
    double m00 = 2.0 * g2 + 2.0 * g23 * e0 * f0 + g33 * f0 * f0;
    double m11 = 2.0 * g2 + 2.0 * g23 * e1 * f1 + g33 * f1 * f1;
    double m01 = g3 + g23 * (e0 * f1 + e1 * f0) + g33 * f0 * f1;
    double twist_value = 2.0 * g2 + g3, flip_value = 2.0 * g2 - g3;
    if (project) {
        twist_value = std::max(twist_value, 0.0);
        flip_value = std::max(flip_value, 0.0);
        // The 2x2 block's projection: itself, zero, or lambda+ (M - lambda- I) / (lambda+ - lambda-).
        const double mean = 0.5 * (m00 + m11), root = std::sqrt(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01);
        const double high = mean + root, low = mean - root;
        if (high <= 0) {
            m00 = m11 = m01 = 0.0;
        } else if (low < 0) {
            const double k = high / (high - low);
            m00 = k * (m00 - low), m11 = k * (m11 - low), m01 *= k;
        }
    }
    return twist_value * twist * twist.transpose() + flip_value * flip * flip.transpose() +
           m00 * d1 * d1.transpose() + m11 * d2 * d2.transpose() + m01 * (d1 * d2.transpose() + d2 * d1.transpose());
}

namespace {

// d vec(J) / d (x0, x1, x2) for J = [x1 - x0, x2 - x0] S: 4 by 6.
Eigen::Matrix<double, 4, 6> jacobian_map(const Eigen::Matrix2d& S) {
    Eigen::Matrix<double, 4, 6> B = Eigen::Matrix<double, 4, 6>::Zero();
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            const int row = 2 * i + j;
            B(row, i) = -(S(0, j) + S(1, j));
            B(row, 2 + i) = S(0, j);
            B(row, 4 + i) = S(1, j);
        }
    return B;
}

// The Newton systems' factorization: Eigen's simplicial LDL^T for small systems, CHOLMOD's
// supernodal LL^T from UntangleParams::cholmod_min_rows on (the numbers are there). The ridge in
// newton_step keeps the systems definite enough for LL^T.
class NewtonSolver {
  public:
    void analyze(const SparseMatrix& H, int cholmod_min_rows) {
        if (H.rows() < cholmod_min_rows) {
            simplicial_.analyzePattern(H);
            return;
        }
        cholmod_ = std::make_unique<Cholmod>();
        configure(cholmod_->cholmod(), true);
        const SerialOpenMP serial;
        cholmod_->analyzePattern(H);
    }

    bool factorize(const SparseMatrix& H) {
        if (!cholmod_) {
            simplicial_.factorize(H);
            return simplicial_.info() == Eigen::Success;
        }
        const SerialOpenMP serial;
        cholmod_->factorize(H);
        return cholmod_->info() == Eigen::Success;
    }

    // H^{-1} r with the last factor.
    Eigen::VectorXd solve(const Eigen::VectorXd& r) const {
        if (!cholmod_) return simplicial_.solve(r);
        return supernodal_solve(*cholmod_->factor(), r);
    }

  private:
    Eigen::SimplicialLDLT<SparseMatrix> simplicial_;
    std::unique_ptr<Cholmod> cholmod_;  // for large systems only
};

// For each free vertex (by its slot), the free vertices of higher slot that share an active
// triangle with it, ascending.
std::vector<std::vector<int>> upper_neighbours(const UntangleProblem& p, const Packing& k) {
    std::vector<std::vector<int>> up(size_t(k.size));
    for (int t : k.active)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                const int i = k.index[p.F(t, a)], j = k.index[p.F(t, b)];
                if (i >= 0 && j >= 0 && i > j) up[size_t(j)].push_back(i);
            }
    for (std::vector<int>& u : up) {
        std::sort(u.begin(), u.end());
        u.erase(std::unique(u.begin(), u.end()), u.end());
    }
    return up;
}

// The Newton Hessian's lower triangle, zero, from upper_neighbours(): free vertex v's variables
// are 2v and 2v+1, so column 2v (2v+1) holds rows 2v and 2v+1 (2v+1 only), then 2u and 2u+1
// for each neighbour u > v, ascending. The pattern setFromTriplets gave (so the same ordering,
// factor and maps, bit for bit), without 36 triplets per triangle to sort. Measured, first call
// of a run: elk's round of 664 rows 2.2 -> 1.1 ms, lion's whole chart (15K rows) 22.7 -> 7.5 ms.
Eigen::SparseMatrix<double> lower_block_pattern(const std::vector<std::vector<int>>& up) {
    const int n = int(up.size());
    Eigen::SparseMatrix<double> H(2 * n, 2 * n);
    int* outer = H.outerIndexPtr();
    for (int v = 0; v < n; ++v) {
        const int d = 2 * int(up[v].size());
        outer[2 * v + 1] = outer[2 * v] + 2 + d;
        outer[2 * v + 2] = outer[2 * v + 1] + 1 + d;
    }
    H.resizeNonZeros(outer[2 * n]);
    int* r = H.innerIndexPtr();
    for (int v = 0; v < n; ++v) {
        *r++ = 2 * v;
        for (int c = 0; c < 2; ++c) {
            *r++ = 2 * v + 1;
            for (int u : up[v]) *r++ = 2 * u, *r++ = 2 * u + 1;
        }
    }
    std::fill(H.valuePtr(), H.valuePtr() + H.nonZeros(), 0.0);
    return H;
}

// The projected Hessian's lower triangle in a pattern made once per untangling: each active
// triangle's 6 by 6 block has fixed slots in the value array, so a Newton step fills it in
// place instead of sorting triplets (measured on lion's whole-chart solve: assembly 0.45 s of
// its 1.6 s).
struct Hessian {
    Eigen::SparseMatrix<double> H;          // lower triangle, 2 #free by 2 #free
    std::vector<std::array<int, 36>> slot;  // per k.active entry, row-major (6 a + b): value index or -1
    std::vector<int> diagonal;              // value index of each diagonal entry
    NewtonSolver solver;  // analysed once, for the pattern

    Hessian(const UntangleProblem& p, const Packing& k, int cholmod_min_rows) {
        const std::vector<std::vector<int>> up = upper_neighbours(p, k);
        H = lower_block_pattern(up);
        const int* outer = H.outerIndexPtr();
        for (int i = 0; i < H.rows(); ++i) diagonal.push_back(outer[i]);
        // Entry (i, j), i >= j, of free vertices a = i / 2 >= b = j / 2.
        auto index = [&](int i, int j) {
            const int a = i / 2, b = j / 2;
            if (a == b) return outer[j] + (i - j);
            const int at = int(std::lower_bound(up[b].begin(), up[b].end(), a) - up[b].begin());
            return outer[j] + (j % 2 == 0 ? 2 : 1) + 2 * at + i % 2;
        };
        slot.reserve(k.active.size());
        for (int t : k.active) {
            std::array<int, 6> var;
            for (int a = 0; a < 6; ++a) {
                const int v = k.index[p.F(t, a / 2)];
                var[a] = v < 0 ? -1 : 2 * v + a % 2;
            }
            std::array<int, 36>& s = slot.emplace_back();
            for (int a = 0; a < 6; ++a)
                for (int b = 0; b < 6; ++b)
                    s[6 * a + b] = var[a] >= 0 && var[b] >= 0 && var[a] >= var[b] ? index(var[a], var[b]) : -1;
        }
        solver.analyze(H, cholmod_min_rows);
    }
};

// Below this many active triangles an evaluation stays on one thread, where waking a second
// would cost about what it saves. Not tuned: the regions it leaves serial (pig's, head's,
// bull's rounds) are repaired in under 0.1 s.
constexpr int kParallelMinTriangles = 2000;

struct Energy {
    const UntangleProblem& p;
    const Packing& k;
    RowMatrix2d& X;  // fixed rows read from here, free rows written from x
    double lambda, eps;
    int threads = 1;
    // Per active triangle: filled side by side, then summed in triangle order, so every sum is
    // the serial one bit for bit whatever the thread count.
    mutable std::vector<double> term;
    mutable std::vector<Eigen::Matrix<double, 6, 1>> grad;
    mutable std::vector<Eigen::Matrix<double, 6, 6>> hess;

    void unpack(const Eigen::VectorXd& x) const {
        for (int v = 0; v < X.rows(); ++v)
            if (k.index[v] >= 0) X.row(v) << x[2 * k.index[v]], x[2 * k.index[v] + 1];
    }

    // Active triangle n's weighted energy; its gradient and projected Hessian with respect to
    // its three vertices' coordinates when asked for.
    double triangle(int n, Eigen::Matrix<double, 6, 1>* gt, Eigen::Matrix<double, 6, 6>* Ht) const {
        const int t = k.active[n];
        const Eigen::Matrix2d& S = p.ref_inverse[t];
        const Eigen::Matrix2d J = edges(X, p.F.row(t).transpose()) * S;
        Eigen::Matrix2d dJ;
        const double e = p.weight[t] * untangle_density(J, lambda, eps, gt ? &dJ : nullptr);
        if (!gt) return e;
        const Eigen::Matrix<double, 4, 6> B = jacobian_map(S);
        const Eigen::Vector4d dj(dJ(0, 0), dJ(0, 1), dJ(1, 0), dJ(1, 1));
        *gt = p.weight[t] * B.transpose() * dj;
        if (Ht) *Ht = p.weight[t] * B.transpose() * untangle_density_hessian(J, lambda, eps, true) * B;
        return e;
    }

    // Energy at x; gradient and projected Hessian (into its pattern) when asked for.
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* g, Hessian* H) const {
        unpack(x);
        const int m = int(k.active.size());
        term.resize(m);
        if (g) grad.resize(m);
        if (H) hess.resize(m);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && m >= kParallelMinTriangles)
        for (int n = 0; n < m; ++n) term[n] = triangle(n, g ? &grad[n] : nullptr, g && H ? &hess[n] : nullptr);
        double e = 0.0;
        for (int n = 0; n < m; ++n) e += term[n];
        if (!g) return e;
        g->setZero(x.size());
        double* values = H ? H->H.valuePtr() : nullptr;
        if (H) std::fill(values, values + H->H.nonZeros(), 0.0);
        for (int n = 0; n < m; ++n) {
            const Eigen::Vector3i tri = p.F.row(k.active[n]).transpose();
            for (int a = 0; a < 3; ++a)
                if (k.index[tri[a]] >= 0) g->segment<2>(2 * k.index[tri[a]]) += grad[n].segment<2>(2 * a);
            if (!H) continue;
            const std::array<int, 36>& slot = H->slot[n];
            for (int a = 0; a < 6; ++a)
                for (int b = 0; b < 6; ++b)
                    if (slot[6 * a + b] >= 0) values[slot[6 * a + b]] += hess[n](a, b);
        }
        return e;
    }
};

// eps once every triangle is positive: f_eps is then a barrier that keeps them so.
constexpr double kBarrierEps = 1e-8;

// Projected Newton with a backtracking line search on f_eps at fixed eps.
struct NewtonResult {
    double energy;
    int iterations;
    bool done = false;  // UntangleParams::step_done said so
};

// Backtracking (Armijo) along d from x at energy e, halving the step up to `tries` times; the
// step must also be admissible. On success x_new and e_new hold the point taken.
bool line_search(const Energy& energy, const Eigen::VectorXd& x, double e, const Eigen::VectorXd& g,
                 const Eigen::VectorXd& d, int tries, const UntangleParams& params, Eigen::VectorXd& x_new,
                 double& e_new) {
    const double slope = d.dot(g);
    if (!(slope < 0) || !d.allFinite()) return false;
    double step = 1.0;
    int k = 0;
    // The halvings past the first boundary contact (UntangleParams::max_step) are skipped:
    // elk's and man's maps the same, their repairs 0.026 -> 0.020 s and 0.112 -> 0.091 s (mean of
    // 5 repair_spread runs each), most of it in the straightened round and the polish.
    if (params.max_step) {  // energy.X holds x here
        RowMatrix2d D = RowMatrix2d::Zero(energy.X.rows(), 2);
        for (int v = 0; v < D.rows(); ++v)
            if (energy.k.index[v] >= 0) D.row(v) = d.segment<2>(2 * energy.k.index[v]).transpose();
        const double bound = params.max_step(energy.X, D);
        for (; k + 1 < tries && step > bound && bound > 0.0; ++k) step *= 0.5;
    }
    for (; k < tries; ++k, step *= 0.5) {
        x_new = x + step * d;
        e_new = energy.evaluate(x_new, nullptr, nullptr);
        if (std::isfinite(e_new) && e_new <= e + 1e-4 * step * slope &&
            (!params.admissible || params.admissible(energy.X)))  // evaluate() left x_new in X
            return true;
    }
    return false;
}

// A Newton step at x with the Hessian assembled and factored there; g receives the gradient.
bool newton_step(const Energy& energy, Hessian& hessian, const Eigen::VectorXd& x, double e, Eigen::VectorXd& g,
                 const UntangleParams& params, Eigen::VectorXd& x_new, double& e_new) {
    Eigen::SparseMatrix<double>& H = hessian.H;
    energy.evaluate(x, &g, &hessian);
    Eigen::VectorXd diagonal(H.rows());
    for (int i = 0; i < H.rows(); ++i) diagonal[i] = H.valuePtr()[hessian.diagonal[i]];
    const double scale = std::max(1e-300, diagonal.cwiseAbs().maxCoeff());
    // A ridge keeps the projected (semi-definite) Hessian factorable; it grows when the step
    // fails (badly scaled meshes), ending near scaled gradient descent.
    for (double ridge = 1e-8; ridge < 1e4; ridge *= 1e3) {
        for (int i = 0; i < H.rows(); ++i) H.valuePtr()[hessian.diagonal[i]] = diagonal[i] + ridge * scale;
        if (hessian.solver.factorize(H) &&
            line_search(energy, x, e, g, hessian.solver.solve(-g), 30, params, x_new, e_new))
            return true;
    }
    return false;
}

struct Orientation {
    double min_det = std::numeric_limits<double>::infinity();
    int inverted = 0;  // det <= 0
};

Orientation orientation(const UntangleProblem& p, const Packing& k, const RowMatrix2d& X) {
    Orientation o;
    for (int t : k.active) {
        const double d = (edges(X, p.F.row(t).transpose()) * p.ref_inverse[t]).determinant();
        o.min_det = std::min(o.min_det, d);
        o.inverted += d <= 0;
    }
    return o;
}

// Whether a Newton run above the barrier has settled where it is (UntangleParams::quiet_*): as
// many triangles inverted as after the step before, the smallest det J up by at most quiet_det
// of itself (or down) and the energy down by at most quiet_drop, for quiet_steps steps in a
// row. The first step has no step before it, so such a run takes quiet_steps + 1 steps at least.
struct Quiet {
    const UntangleParams& params;
    Orientation last{-std::numeric_limits<double>::infinity(), -1};
    int steps = 0;

    bool settled(const Orientation& o, double drop, double energy) {
        const bool still = drop <= params.quiet_drop * energy && o.inverted == last.inverted &&
                           o.min_det - last.min_det <= params.quiet_det * std::abs(last.min_det);
        steps = still ? steps + 1 : 0;
        last = o;
        return steps >= params.quiet_steps;
    }
};

// Stops when a step moves no coordinate by more than 1e-12 of `length` (a typical edge): a
// relative energy test alone would stop early where a few tiny inverted triangles carry a
// negligible share of the energy, so above the barrier it also needs the inverted triangles
// settled (Quiet). With none inverted (eps at the barrier) it does stop on the energy.
NewtonResult newton_minimize(const Energy& energy, Hessian& hessian, Eigen::VectorXd& x, int max_iterations,
                             double length, const UntangleParams& params) {
    Eigen::VectorXd g(x.size()), x_new;
    NewtonResult r{energy.evaluate(x, nullptr, nullptr), 0};
    const bool barrier = energy.eps <= kBarrierEps;
    int stale = params.stale_steps;  // no factor at this eps yet
    Quiet quiet{params};
    for (; r.iterations < max_iterations; ++r.iterations) {
        // Asked between steps too: on a large chart one step takes seconds.
        if (r.iterations > 0 && params.keep_going && !params.keep_going()) break;
        double e_new = r.energy;
        bool accepted = false, fresh = false;
        if (barrier && stale < params.stale_steps) {  // the last factor, while it gives steps
            ++stale;
            energy.evaluate(x, &g, nullptr);
            accepted = line_search(energy, x, r.energy, g, hessian.solver.solve(-g), 3, params, x_new, e_new);
        }
        if (!accepted) {
            stale = 0;
            fresh = accepted = newton_step(energy, hessian, x, r.energy, g, params, x_new, e_new);
        }
        if (!accepted) break;
        const double moved = (x_new - x).lpNorm<Eigen::Infinity>();
        x.swap(x_new);
        const double drop = r.energy - e_new;
        r.energy = e_new;
        if (params.step_done && params.step_done(energy.X)) {  // energy.X holds x (the line search left it there)
            ++r.iterations;
            r.done = true;
            break;
        }
        // With every triangle positive (eps at the barrier) the energy says it all, and a step
        // that lowers it by under 1e-6 ends the run (measured: lion's repair 3.4-4.7 s -> 2.3-3.2 s,
        // mech-holes-shark 2.0-2.6 -> 1.5 s, README "Valid layouts" unchanged to 4 digits). Only
        // a fresh Newton step tells: one from an old factor may just be a poor direction.
        if (moved <= 1e-12 * length || (barrier && (fresh || params.stale_steps == 0) && drop <= 1e-6 * e_new) ||
            (!barrier && params.quiet_steps > 0 && quiet.settled(orientation(energy.p, energy.k, energy.X), drop, e_new))) {
            ++r.iterations;
            break;
        }
    }
    energy.unpack(x);
    return r;
}

}  // namespace

double untangle_energy(const UntangleProblem& p, const RowMatrix2d& X, double lambda, double eps) {
    double e = 0.0;
    for (int t = 0; t < p.F.rows(); ++t)
        e += p.weight[t] * untangle_density(edges(X, p.F.row(t).transpose()) * p.ref_inverse[t], lambda, eps);
    return e;
}

Eigen::VectorXd jacobian_determinants(const UntangleProblem& p, const RowMatrix2d& X) {
    Eigen::VectorXd d(p.F.rows());
    for (int t = 0; t < p.F.rows(); ++t) d[t] = (edges(X, p.F.row(t).transpose()) * p.ref_inverse[t]).determinant();
    return d;
}

UntangleResult untangle(const UntangleProblem& p, RowMatrix2d& X, const UntangleParams& params) {
    const Packing k = pack(p, int(X.rows()));
    UntangleResult r;
    if (k.size == 0) {
        r.min_det = orientation(p, k, X).min_det;
        r.untangled = r.min_det > 0;
        return r;
    }
    Eigen::VectorXd x(2 * k.size);
    for (int v = 0; v < X.rows(); ++v)
        if (k.index[v] >= 0) x.segment<2>(2 * k.index[v]) = X.row(v).transpose();
    Energy energy{p, k, X, params.lambda, 1.0, params.threads, {}, {}, {}};
    Hessian hessian(p, k, params.cholmod_min_rows);
    double area = 0.0;
    for (int t : k.active) area += p.weight[t];
    const double length = std::sqrt(area / std::max<size_t>(1, k.active.size()));
    Orientation o = orientation(p, k, X);
    // First eps from the update rule with the smallest decrease (sigma = 0.1).
    const double mu0 = 0.9 * chi(o.min_det, 1.0);
    // A start without folds is kept without folds: eps tiny makes f_eps a barrier at once.
    energy.eps = o.inverted == 0 ? kBarrierEps
                 : o.min_det < mu0 ? std::min(params.max_eps, 2.0 * std::sqrt(mu0 * (mu0 - o.min_det)))
                                   : kBarrierEps;
    int fewest = o.inverted, stalled = 0, positive_rounds = 0;
    for (int outer = 1; outer <= params.max_outer; ++outer) {
        if (params.keep_going && !params.keep_going()) break;
        r.outer_iterations = outer;
        const double e_prev = energy.evaluate(x, nullptr, nullptr);
        const NewtonResult inner = newton_minimize(energy, hessian, x, params.newton_iterations, length, params);
        r.inner_iterations += inner.iterations;
        energy.unpack(x);
        if (inner.done || (params.done && params.done(X))) break;
        o = orientation(p, k, X);
        // Done once every triangle is positive and the energy has settled; given up when the
        // number of inverted triangles stops falling (the fixed rest leaves no room).
        if (o.inverted == 0 && (e_prev - inner.energy <= 1e-4 * e_prev || ++positive_rounds >= params.polish_rounds))
            break;
        stalled = o.inverted < fewest ? 0 : stalled + 1;
        fewest = std::min(fewest, o.inverted);
        if (stalled >= params.stall_rounds) break;
        if (outer >= params.hopeless_after && o.inverted > params.hopeless_inverted) {
            r.hopeless = true;
            break;
        }
        const double sigma = std::max(1.0 - inner.energy / e_prev, 0.1);
        const double mu = (1.0 - sigma) * chi(o.min_det, energy.eps);
        energy.eps = o.inverted == 0 || o.min_det >= mu ? kBarrierEps
                                                        : std::min(params.max_eps, 2.0 * std::sqrt(mu * (mu - o.min_det)));
    }
    energy.unpack(x);
    r.min_det = orientation(p, k, X).min_det;
    r.untangled = r.min_det > 0;
    return r;
}

}  // namespace bfree
