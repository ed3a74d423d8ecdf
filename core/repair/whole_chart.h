#pragma once
// The whole-chart solve (repair.h, WHOLE CHART): SCAF (Jiang et al. 2017) from a valid
// embedding, on the caller's thread or beside the rounds. Internal to core/repair.
#include <atomic>
#include <functional>
#include <future>

#include "core/repair/setup.h"

namespace bfree::repair_detail {

// SCAF's map, and how it got there (for the repair's note).
struct WholeChart {
    RowMatrix2d UV;              // in the input's orientation
    int scaffolds = 0;           // rebuilds taken (not the last of a settled run: it gained nothing)
    double start_min_det = 0.0;  // smallest det J of the start: how squeezed SCAF begins
    bool input_loop = false;     // started inside the input's outer loop, not a circle
    int curls = 0;               // of that loop, straightened first (straighten_curls)
    int unfolded = 0;            // folds of the embedding there, untangled (unfold_near)
    double seconds = 0.0;        // of the whole solve
    double area_weight = 0.0;    // SCAF's lambda at its end (raised where its minimum missed the bar)
    bool beside_rounds = false;  // started beside the other attempt's rounds (WholeChartBeside)
    bool from_memo = false;      // its first run taken from RepairParams::circle_chart
};

// The last resort when the rounds leave faults, or would not be local: SCAF (Jiang et al.
// 2017) on the whole chart from whole_chart_start(), until in.params.whole_chart_goal. Each
// iteration re-triangulates the outside (triangulate_exterior) and takes barrier Newton steps
// on chart + scaffold, so the chart stays injective throughout (measured: 3 Newton steps per
// scaffold left couplingdown at qc 12.6 after 27 iterations, 20 reach 1.18 in 5).
// keep_going: asked between Newton steps, the start's included; threads: read for the start and
// before each scaffold's Newton run (it may change while this runs beside the rounds:
// WholeChartBeside).
WholeChart whole_chart(const Setup& in, const std::function<bool()>& keep_going, const std::atomic<int>& threads);

// SCAF on its own thread, beside the other attempt's rounds once the leading attempt has
// failed: its map is needed unless those rounds end valid, so it no longer waits for them
// (man's slow runs spend 1.2-3 s in the two attempts' rounds one after the other before a
// 3-4 s SCAF). Each gets one core while both run, SCAF both once the rounds are over. The
// choice between their maps depends on fault counts only, as before.
class WholeChartBeside {
  public:
    WholeChartBeside(const Setup& in, Permission& permission) : in_(in), permission_(permission) {}
    ~WholeChartBeside() { stop(); }  // the future's destructor then waits for a quick end

    void start() {
        future_ = std::async(std::launch::async, [this] {
            return whole_chart(in_, [this] { return !stopped_ && permission_.keep_going(); }, threads_);
        });
    }
    bool started() const { return future_.valid(); }  // and its map not taken yet
    void stop() { stopped_ = true; }                  // its map is not needed
    void use_both_cores() { threads_ = 2; }           // the rounds are over
    // Stops it and waits for its end (within a Newton step), before the cores go to other work.
    void finish() {
        stop();
        if (future_.valid()) future_.wait();
    }
    WholeChart get() {
        WholeChart w = future_.get();
        w.beside_rounds = true;
        return w;
    }

  private:
    const Setup& in_;
    Permission& permission_;
    std::atomic<bool> stopped_{false};
    std::atomic<int> threads_{1};
    std::future<WholeChart> future_;
};

}  // namespace bfree::repair_detail
