#pragma once
// The input of a repair and what its parts share: the checks of a candidate map and the
// permission to go on. Internal to core/repair.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "core/metrics/distortion.h"
#include "core/param/boundary.h"
#include "core/param/stage_result.h"
#include "core/repair/repair.h"

namespace bfree::repair_detail {

// METRICS.md summary of fd over the faces with mask = 1 only (the others count as degenerate,
// which summarize() leaves out of every mean).
DistortionSummary summary_on(FaceDistortion fd, const std::vector<char>& mask);

// The input of a repair, counter-clockwise, and what every attempt shares.
struct Setup {
    const Mesh& mesh;
    const RepairParams& params;
    Boundary boundary;
    std::vector<int> loop_of;
    double sign;       // the input's orientation: X0 = UV mirrored by it
    RowMatrix2d X0;
    StageDiagnostics input;
    std::vector<char> sliver;  // #F faces above kSliverQC in the input
    std::vector<char> kept;    // #F faces neither flipped nor degenerate in the input
    double kept_area = 0.0;    // their area_log_abs_mean in the input
    double kept_qc = 1.0;      // their qc_mean in the input
};

// A candidate map's faults, and the distortion of the faces that were no fault in the input
// (in.kept): one per-face pass without angles. The repair checks every round, SCAF's map and
// the polish so (measured on bull: the checks were a quarter of its repair's time, most of it
// the corner angles' atan2, which no check needs).
struct Check {
    StageDiagnostics faults;
    DistortionSummary kept;
};
Check check(const Setup& in, const RowMatrix2d& UV);

// Why a map with fewer faults is still no gain: it blows the other faces up (empty when it does
// not); s: its Check::kept. Measured: anchor, valid but one arm at area_log_abs_mean 4.07
// where the input had 0.22; femur cut with --landmarks 2, 191 -> 148 faults left but qc_mean
// 1.74 -> 4.4e6. qc counts only for a map that is final (`with_qc`): a round's slivers are the
// next round's to mend (man's first round ends at qc_mean 26, and rejecting it made the repair
// 1.0 s -> 4.0 s).
std::string blown_up(const Setup& in, const DistortionSummary& s, bool with_qc);

// The bar (bfree::within_bar) for s, a Check::kept, against the input's kept faces.
bool within_bar(const Setup& in, const DistortionSummary& s);

// "0.123 s" for the log.
std::string seconds_text(double s);

// Whether the repair may go on: the caller's keep_going and the time limit. Both attempts ask
// it from their own threads, so the caller's callback is serialised, and a "stop" stays a stop.
class Permission {
  public:
    Permission(const RepairParams& params, std::chrono::steady_clock::time_point deadline)
        : params_(params), deadline_(deadline) {}
    bool keep_going() {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!cancelled_ && params_.keep_going && !params_.keep_going()) cancelled_ = true;
        return !cancelled_ && std::chrono::steady_clock::now() < deadline_;
    }
    bool cancelled() {
        keep_going();
        const std::lock_guard<std::mutex> lock(mutex_);
        return cancelled_;
    }
    bool past_deadline() const { return std::chrono::steady_clock::now() > deadline_; }

  private:
    const RepairParams& params_;
    std::chrono::steady_clock::time_point deadline_;
    std::mutex mutex_;
    bool cancelled_ = false;
};

}  // namespace bfree::repair_detail
