#pragma once
// Foldover repair (beyond the paper, METHOD.md): takes any stage's map and removes flipped and
// degenerate triangles and UV boundary self-intersections, moving only a region around them
// while the trouble is local (else the whole chart: WHOLE CHART below).
//
// How: the bad faces grow by a few rings into a free region; everything else is fixed. The
// region is untangled (Garanzha et al. 2021, core/repair/untangle.h) with each good triangle's
// own current shape as its reference (so the energy's minimum is "unchanged") and each bad
// triangle's 3D shape at the local map scale. Inner loops that take part are closed by a fan
// around a free centre, so a collapsed hole must reopen (fan triangles positive) and cannot
// overlap anything; outer-loop crossings get a scaffold to a fixed circle around the chart
// (core/repair/scaffold.h, from the second round on), so the outer boundary cannot overlap
// itself either. A round that leaves anything invalid is followed by one with a region twice as
// wide (four times after a round that left more faults than the best so far), started from the
// best map so far; a round's map counts as better only with fewer faults and without blowing up
// the other faces' area distortion. When the input has UV slivers, a second attempt also lets them aim for their
// 3D shape: both attempts' first rounds run on two threads, the one that left fewer faults goes
// on, the other only if it fails (with the whole-chart solve beside it, below), and the better
// attempt is returned (the choice follows the fault counts alone, so the result does not depend
// on thread timing).
//
// POLISH: a valid map's region was only asked to keep its input shape, and where a collapsed
// hole reopened that shape is far from the surface. So the winning round's problem runs once
// more from its valid end, every chart face with a free vertex now aiming for its 3D shape at
// the chart's global scale; the barrier keeps faces positive and each step must leave the
// boundary loops without crossings, so the result stays valid (else the unpolished map is
// kept). Measured with rounds only (no size limit), area_log_abs_mean on the unflipped faces:
// lion 0.83 -> 0.58 (input 0.70), mech-holes-shark 0.83 -> 0.75 (0.70), pig 1.11 -> 0.94
// (0.92), elephant-with-holes 0.42 -> 0.34 (0.32, qc_mean 2.18 -> 1.77 against 1.62).
//
// WHOLE CHART: rounds are for local faults. One that would free more than local_share of the
// chart's vertices, or move more than moving_share of that count (chart, fans and scaffold
// together), stops the rounds, and so does a start with over a third of its triangles
// inverted, or a last round with faults left. Then SCAF
// (Jiang, Schaefer, Jin, Panozzo 2017) maps the whole chart, hole fans included. It starts from
// Floater's mean value embedding (embedding.h) inside the input's own outer loop
// where that is valid (its curls straightened first, straighten_curls.h), else with the outer
// loop on a circle, every face aiming for its 3D shape; each iteration re-triangulates the outside
// (triangulate_exterior in core/repair/scaffold.h) and
// takes barrier Newton steps that keep every triangle positive, so the chart stays injective.
// Measured on README "Valid layouts": elephant-with-holes 14.9 s -> 1.1 s, lion 5.6 -> 3.5 s,
// pig 0.44 -> 0.13 s, all valid and within 10% of the input's distortion. couplingdown had 4
// crossings left after 45 s of rounds and is now valid in 1 s. It stops where SCAF itself
// would (WholeChartGoal::Settled), or sooner, once the chart is as good as its input was (Input).
// Settled maps that miss the 10% bar on the other faces (an ARAP-refined input, whose
// area distortion is below SCAF's minimum's) go on with a higher area weight (whole_chart.cpp,
// AREA WEIGHT).
//
// Files: setup.h (the input and the checks every part shares), region.h (a region's untangling
// problem), rounds.h (the rounds and the polish), whole_chart.h (SCAF), repair.cpp (the two
// attempts and the choice between maps); untangle.h, scaffold.h, embedding.h and
// straighten_curls.h below them.
#include <functional>
#include <memory>

#include "core/param/stage_result.h"

namespace bfree {

// SCAF's whole-chart solve from the circle depends on the mesh alone, up to the input map's scale:
// the Pipeline's fallback repairs of several stages' maps of one mesh share it through this
// (measured: a plane with 1,600 holes cut open ran it 3 times, 15 s each). Opaque; one repair at
// a time.
struct CircleChartMemo;
std::shared_ptr<CircleChartMemo> make_circle_chart_memo();

// How far SCAF's whole-chart solve goes.
enum class WholeChartGoal {
    // Until a scaffold lowers the energy by under 1e-4 of it: SCAF's own end, the least
    // distorted map it gives.
    Settled,
    // Until the chart has no flipped or degenerate face and its qc_mean and area_log_abs_mean
    // over all faces are at most the input's over the faces that were neither flipped nor
    // degenerate: a map as good as the input was where it was fine, sooner. Measured (README
    // "Valid layouts", 5 runs each): lion's repair 0.43 -> 0.24 s, mech-holes-shark's 0.22 ->
    // 0.15 s; their area_log_abs_mean on those faces 0.58 -> 0.70 and 0.55 -> 0.62 (input 0.70).
    Input,
};

struct RepairParams {
    int rings = 2;            // first free region: this many vertex rings around each bad face
    int max_rounds = 6;       // rings double after a round that improved, else quadruple
    int scaffold_rings = 8;   // vertex rings of the scaffold, its fixed circle included
    // Before a scaffold round, small curls of the outer loop are straightened and the round runs
    // without the scaffold (OUTER CURLS in core/repair/rounds.h).
    bool straighten_outer_curls = true;
    double fan_weight = 0.5;  // hole fans against chart faces (per unit of reference area)
    double scaffold_weight = 1e-3;
    // Once valid, the freed region aims for its 3D shape instead of its input shape (POLISH below).
    bool polish = true;
    // A round that would free more than this share of the chart's vertices is not local any
    // more: the rounds stop, and SCAF solves the whole chart (see repair.h, "WHOLE CHART").
    double local_share = 0.25;
    // The same for everything a round moves: chart, fans and scaffold. Measured: turbine's
    // rounds 2 and 3 would move 8.2K-8.6K vertices against a 10.1K-vertex chart and took 6 s
    // each, SCAF alone 5.7 s for the same map; elk's second round moves 749 of 1,723 (43%) and
    // stays within 1% of its input, where SCAF's map has qc_mean +27% (at 0.25 it went there).
    double moving_share = 0.5;
    int scaf_iterations = 100;  // scaffold rebuilds at most; 0: no whole-chart solve
    WholeChartGoal whole_chart_goal = WholeChartGoal::Settled;  // how far SCAF goes (above)
    // The polish's area term against its angle term (UntangleParams::lambda). Measured on README
    // "Valid layouts", unflipped faces' qc_mean / area_log_abs_mean against the input's:
    // elephant-with-holes +10.8% / +1.3% at 1, +9.2% / +5.7% at 0.9, +7.5% / +10.7% at 0.8;
    // the other maps stay within 10% for all three.
    double polish_area_weight = 0.9;
    // The repair stops after about this many seconds (checked between untangling iterations);
    // the best map so far is returned, and a note says so.
    double max_seconds = 120.0;
    // Asked between untangling iterations and rounds; false stops the repair with CancelledError.
    std::function<bool()> keep_going;
    // Where set, a whole-chart solve from the circle is taken from here if an earlier repair of
    // the same mesh made it, else stored (WholeChartGoal::Settled only: Input stops by the input).
    std::shared_ptr<CircleChartMemo> circle_chart;
};

// UV: #V by 2, a map of the disk-like mesh (holes allowed). Returns the repaired map with its
// diagnostics; a map with nothing to repair comes back unchanged. When some fault survives all
// rounds the best round is returned, its remaining faults in diagnostics and a note. Throws
// CancelledError when params.keep_going returns false.
StageResult repair_map(const Mesh& mesh, const RowMatrix2d& UV, const RepairParams& params = {});

// The bar for a repair: qc_mean and area_log_abs_mean on the faces that needed none
// (neither flipped nor degenerate before) at most 10% above their input's.
constexpr double kDistortionBar = 1.1;
// A valid map whose symmetric Dirichlet energy over all its faces is above this is squeezed: an
// isometry has 1; the default repairs of CGAL's meshes end at 1.0-73 (mpi_triang at 1.3e4,
// cheese's from the circle at 5.2e3), femur's squeezed ones at 1e22-1e23.
constexpr double kSqueezedDirichlet = 100.0;
// Where every repair leaves faults, SCAF's valid map past the bar is still returned below this
// (and the Pipeline then weighs it against the earlier stages' repairs as squeezed); above it,
// faces are collapsed to nothing. Measured, SCAF's map against the circle's, which the Pipeline
// took otherwise: the wavy plane with 1,600 holes cut open 254 (qc_mean 34, area 5.3, against
// the circle's 1,302 and 8.0, at 1.5e8); cheese 1.4e4 (85 and 5.0 at 5.2e3); cow with 178 holes
// free 5.4e20 (qc_mean 65 against the circle's 4.8 at 3.3e21: comparing such sums is meaningless).
constexpr double kCollapsedDirichlet = 1e4;
bool within_bar(const DistortionSummary& after, const DistortionSummary& before);

// The same for a result of repair_map(), from its values (true when it had nothing to repair).
bool kept_the_rest(const StageResult& repaired);

}  // namespace bfree
