#pragma once
// The rounds of growing regions (repair.h) and the polish of a valid round. Internal to
// core/repair.
#include <atomic>
#include <chrono>
#include <memory>
#include <sstream>
#include <string>

#include "core/repair/region.h"
#include "core/repair/setup.h"

namespace bfree::repair_detail {

// An attempt's best map so far (or SCAF's, when that did better), and how it came about.
struct Attempt {
    int faults;
    RowMatrix2d UV;  // in the input's orientation
    StageDiagnostics diagnostics;  // its faults
    int unknowns = 0;  // moving vertices of the round that gave UV (chart, fans, scaffold), or SCAF's
    std::string log;
    std::shared_ptr<const Augmented> round;  // the problem of the round that gave UV, at its end
};

// One attempt's rounds of growing regions (see repair.h), one round per call of next_round().
// `sliver_targets`: UV slivers aim for their 3D shape, and the rounds start from Tutte's
// embedding (embedded_start): the second attempt differs from the first in both.
class Rounds {
  public:
    Rounds(const Setup& in, bool sliver_targets, Permission& permission)
        : in_(in),
          permission_(permission),
          faults_{std::vector<char>(in.mesh.num_faces(), 0),
                  sliver_targets ? in.sliver : std::vector<char>(in.mesh.num_faces(), 0),
                  std::vector<char>(in.boundary.loops.size(), 0), false},
          before_(fault_count(in.input)),
          best_{before_, RowMatrix2d(), in.input, 0, "", nullptr},
          start_(in.X0),
          mean_value_start_(!sliver_targets),
          rings_(in.params.rings) {
        add_faults(in.mesh, in.input, in.boundary, in.loop_of, faults_);
        untangle_params_.keep_going = [this] { return !abandoned_ && permission_.keep_going(); };
    }

    // Threads for its untangling: 1 while the other attempt runs beside it.
    void set_threads(int threads) { untangle_params_.threads = threads; }

    // Ends the running round early (from another thread); its outcome no longer matters.
    void abandon_round() { abandoned_ = true; }

    bool finished() const { return finished_ || abandoned_ || best_.faults == 0 || round_ >= in_.params.max_rounds; }
    int faults() const { return best_.faults; }          // of the best map so far
    int last_faults() const { return last_faults_; }     // the last round's, which may be worse
    Attempt result() const {
        Attempt a = best_;
        a.log = log_.str();
        return a;
    }

    void next_round();

  private:
    // A round's problem: the region's untangling (chart, fans, scaffold), how many of its
    // vertices move, and whether its outer loop's curls were straightened (OUTER CURLS below).
    struct Problem {
        Augmented a;
        int moving = 0;
        bool curled = false;
    };
    // The next round's problem, placed at its start; false when the round is left to the whole
    // chart (too large, or a hopeless start), with the reason logged.
    bool round_problem(Problem& r);
    UntangleParams round_params(const Problem& r) const;
    // Keeps the round's map when it is the best so far, and sets the next round's region.
    void take_outcome(Problem r, const UntangleResult& u, std::chrono::steady_clock::time_point started);

    // Places a's free chart part by Floater's mean value embedding of the round's references
    // (the good faces' own shapes, the faults' 3D ones; the first attempt) or by Tutte's (the
    // second, and where the mean value solve fails). The scaffold keeps its outward strips
    // while part of the chart is fixed (the embedding would drag it across the fixed part).
    // Mean value weights reproduce a valid planar input (linear precision), so around interior
    // folds the start is nearly the input and often valid already: bull's first region has 2
    // triangles inverted with Tutte, none with mean value weights; elk 24 -> 0, man 47 -> 7-12.
    // Both kinds race (repair.h): dino's first round is valid only from Tutte's start (0.02 s;
    // with mean value starts in both attempts it went to SCAF, 0.5 s), bull's only from the mean
    // value one. Measured over the 117 CGAL meshes: with both attempts from mean value starts
    // only dino's map differs, and man's repair is 0.35 instead of 0.46 s (mean of 8 inputs),
    // as the second attempt's Tutte round 1 (0.13 s) no longer holds back the first one's
    // (0.02 s); turbine 3.16 -> 3.06 s. False when the start is hopeless (hopeless_start) and
    // a whole-chart solve may follow.
    bool embedded_start(Augmented& a) const;

    // OUTER CURLS: where a scaffold round would come next, the crossings left may be small curls
    // of the outer loop (a few edges looping over their neighbours where a cut ends), which
    // straighten_curls lays on shallow outward arcs, as for SCAF's start. The round then runs
    // without a scaffold, each Newton step refused if it makes a boundary crossing. Tried once
    // per attempt; true when X (a round's start, counter-clockwise) now has no crossing.
    // Measured: elk's second round 69 Newton steps with its 1,232-vertex scaffold -> 18 without
    // (qc on the other faces +0.5% -> +4.2% of its input's), man's 140 with 5,744 -> 15 (+0.6%
    // -> +1.9%).
    bool straightened(RowMatrix2d& X);

    const Setup& in_;
    Permission& permission_;
    Faults faults_;
    int before_;
    Attempt best_;
    RowMatrix2d start_;  // the best map so far, counter-clockwise
    bool mean_value_start_;  // else Tutte's (embedded_start)
    UntangleParams untangle_params_;
    int round_ = 0, rounds_without_gain_ = 0, rings_, last_faults_ = 0;
    bool finished_ = false;
    bool curls_tried_ = false;
    std::atomic<bool> abandoned_{false};
    std::ostringstream log_;
};

// After a valid round (see repair.h, "polish"): the round's own problem once more, from its end,
// where chart and hole fans are all positive, but now every chart face with a free vertex aims
// for its 3D shape at the chart's global scale. Started valid, f_eps is a barrier (eps tiny), so
// no face flips; a step must also leave the boundary loops without crossings, which is what the
// round's scaffold was for, so it is left out (measured on man: polish 0.48 s -> 0.05 s, qc
// 1.2777 -> 1.2783, area 0.3084 -> 0.3080). Returns the map in the input's orientation with its
// (empty) faults, or no map when it is not valid after all.
struct Polished {
    RowMatrix2d UV;  // no rows: not valid
    StageDiagnostics faults;
    DistortionSummary kept;  // on the faces that needed no repair (Check::kept)
};
Polished polish(const Setup& in, const Augmented& round, Permission& permission);

}  // namespace bfree::repair_detail
