// The headless half of App: script commands (script.h lists them).
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/io/json_text.h"
#include "app/io/report.h"
#include "app/viewer/app.h"

namespace bfree::viewer {
namespace {

constexpr int kSettleFrames = 2;  // ImGui sizes auto-resized windows one frame late
constexpr std::chrono::seconds kWaitLimit(40);  // waitpicks / waitdone give up after this

// The whole word read by `read` (std::stoi, std::stof), or nothing: "3x" is not 3, and the
// library's own words ("stoi") never reach the user.
template <typename Read>
auto whole_word(const std::string& word, Read read) -> std::optional<decltype(read(word, nullptr))> {
    size_t used = 0;
    try {
        const auto v = read(word, &used);
        if (!word.empty() && used == word.size()) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

int integer(const std::string& word) {
    const auto v = whole_word(word, [](const std::string& w, size_t* used) { return std::stoi(w, used); });
    if (!v) throw std::invalid_argument("not an integer: '" + word + "'");
    return *v;
}

// Argument i, or an error that says it is missing (std::vector::at had said "_M_range_check").
const std::string& argument(const ScriptCommand& c, size_t i) {
    if (i >= c.words.size()) throw std::invalid_argument("missing argument " + std::to_string(i));
    return c.words[i];
}

int number(const ScriptCommand& c, size_t i) { return integer(argument(c, i)); }

// A finite number in [lo, hi] (a zoom of nan had blanked its pane).
float real(const ScriptCommand& c, size_t i, float lo, float hi) {
    const std::string& word = argument(c, i);
    const auto read = whole_word(word, [](const std::string& w, size_t* used) { return std::stof(w, used); });
    if (!read || !std::isfinite(*read)) throw std::invalid_argument("not a finite number: '" + word + "'");
    const float v = *read;
    if (v < lo || v > hi) {
        std::ostringstream range;
        range << word << " is outside [" << lo << ", " << hi << "]";
        throw std::invalid_argument(range.str());
    }
    return v;
}

bool on_off(const ScriptCommand& c) {
    if (c.words.size() < 2 || (c.words[1] != "on" && c.words[1] != "off")) throw std::invalid_argument("expected on|off");
    return c.words[1] == "on";
}

// The index of v in `allowed`, else an error naming `what` and the choices: a typo in a script
// must not quietly run the default.
int one_of(const std::string& what, const std::string& v, const std::vector<std::string>& allowed) {
    for (size_t i = 0; i < allowed.size(); ++i)
        if (allowed[i] == v) return int(i);
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : "|") + a;
    throw std::invalid_argument(what + " " + list + ", got '" + v + "'");
}

// A script's save or export replaces what is there without asking (it says so itself); the
// open mesh is never replaced (App::may_write).
Action replacing(Action a) {
    a.replace = true;
    return a;
}

int pane_index(const ScriptCommand& c, int pane_count) {
    const int p = number(c, 1) - 1;
    if (p < 0 || p >= pane_count) throw std::invalid_argument("no pane " + c.words[1]);
    return p;
}

}  // namespace

// "ranges: 1-33.1 1-33.1 ..." per pane as its colorbar shows it ("log" after a log one).
void App::print_ranges() const {
    if (view_.color == ColorMode::Checker) return;
    std::cout << "ranges:";
    for (int i = 0; i < view_.pane_count; ++i) {
        const ValueRange r = shown_range(view_, ranges_, view_.panes[i].stage);
        std::cout << " " << r.lo << "-" << r.hi << (r.log ? " log" : "");
    }
    std::cout << "\n";
}

void App::print_state() const {
    if (!doc_) {
        std::cout << "state: no document\n";
        return;
    }
    std::cout << "state: mesh " << doc_->path << " picks " << doc_->cut.picks().size() << " polylines "
              << doc_->cut.polylines().size() << " cut_edges " << doc_->check.cut_edges << " disk "
              << (doc_->check.is_disk ? 1 : 0) << " check '" << doc_->check.message << "'\n";
    if (!view_.hovered_fault.empty()) std::cout << "hover: " << view_.hovered_fault << "\n";
    if (view_.confirm) std::cout << "confirm: " << view_.confirm_question << "\n";
    if (view_.show_open)
        std::cout << "open: '" << view_.open_path << "' lists " << view_.open_listing.folder << ": "
                  << view_.open_listing.entries.size() << " entries, " << view_.open_listing.others << " other files\n";
    if (view_.preview_checked && !view_.preview_path.empty())
        std::cout << "preview: disk " << (view_.preview_is_disk ? 1 : 0) << " '" << view_.preview_message << "'\n";
    std::cout << "params: " << json_text(to_json(doc_->params)) << "\n";  // as the CLI's report has them
    const char* colors[] = {"checker", "qc", "area", "angle"};  // as the script's `color` names them
    std::cout << "view: color " << colors[int(view_.color)] << " panes " << view_.pane_count << " (";
    for (int i = 0; i < view_.pane_count; ++i)
        std::cout << (i ? " " : "") << (view_.panes[i].view == PaneView::UV ? "uv" : "3d");
    std::cout << ")\npanes:";
    for (int i = 0; i < view_.pane_count; ++i) std::cout << " " << stage_name(view_.panes[i].stage);
    std::cout << "\n";
    print_ranges();
    if (!doc_->file_map.empty()) {  // in every pane until a run; no stage is computed yet
        std::cout << "results: none yet, showing the " << doc_->file_map << " (flipped "
                  << doc_->records[0].result.metrics.flipped << ")\n";
        for (int k = 0; k < kNumStages; ++k) std::cout << "stage " << stage_name(Stage(k)) << " not-run\n";
        std::cout << std::flush;
        return;
    }
    const std::string what = outdated(*doc_);
    std::cout << "results: "
              << (doc_->stages_reset ? "none (reset)" : what.empty() ? "current" : "outdated (" + what + " changed)")
              << " (" << last_run_text(*doc_) << ")\n";
    for (int k = 0; k < kNumStages; ++k) {
        const StageRecord& r = doc_->records[k];
        std::cout << "stage " << stage_name(Stage(k)) << " " << state_name(r.state) << " flipped " << r.result.metrics.flipped;
        if (r.state == StageState::Done && r.source) std::cout << " from " << stage_name(*r.source);
        if (r.state != StageState::Stale && !outdated(*doc_, Stage(k)).empty()) std::cout << " outdated";
        std::cout << "\n";
    }
    std::cout << std::flush;
}

void App::script_step(Actions& actions) {
    if (settle_frames_ > 0) {
        --settle_frames_;
        return;
    }
    if (timed_frames_ > 0 || !script_running()) return;
    const ScriptCommand& cmd = script_[script_pos_];
    bool done = true;
    try {
        done = run_command(cmd, actions);
    } catch (const std::exception& e) {
        log("error: script line " + std::to_string(cmd.line) + " (" + cmd.words[0] + "): " + e.what());  // exit 1 (log)
    }
    if (!done) {
        if (wait_frames_++ == 0) wait_start_ = std::chrono::steady_clock::now();
        return;
    }
    wait_frames_ = 0;
    ++script_pos_;
    // Around waitrunning the commands must land while the job runs, not frames later.
    const bool next_waits = script_running() && script_[script_pos_].words[0] == "waitrunning";
    settle_frames_ = cmd.words[0] == "waitrunning" || next_waits ? 0 : kSettleFrames;
}

// Returns false while the command waits (it runs again next frame). Each group of commands
// answers nullopt for a word that is not its own.
bool App::run_command(const ScriptCommand& c, Actions& actions) {
    std::optional<bool> done = output_command(c);
    if (!done) done = wait_command(c);
    if (!done) done = document_command(c, actions);
    if (!done) done = view_command(c);
    if (done) return *done;
    if (c.words[0] != "set") throw std::invalid_argument("unknown command");
    actions.push_back(set_command(c));
    return true;
}

// Frames, screenshots and printed state.
std::optional<bool> App::output_command(const ScriptCommand& c) {
    const std::string& w = c.words[0];
    if (w == "frames") {
        timed_frames_ = number(c, 1);
    } else if (w == "spin") {
        // spin PANE|all N: orbit 2 degrees per frame for N timed frames (frame timings while moving)
        spin_pane_ = argument(c, 1) == "all" ? kSpinAll : pane_index(c, view_.pane_count);
        timed_frames_ = number(c, 2);
    } else if (w == "screenshot") {
        // New numbers are drawn in the columns sized for the old ones for a frame (ImGui sizes
        // tables one frame late): a screenshot then had "104" for 10474 flipped faces.
        if (runner_.busy() || frames_since_results_ <= kSettleFrames) return false;
        if (c.words.size() < 2) throw std::invalid_argument("screenshot FILE [PANE]");
        const int pane = c.words.size() > 2 ? pane_index({c.line, {w, c.words[2]}}, view_.pane_count) : -1;
        screenshots_.push_back({c.words[1], pane});
    } else if (w == "screenshot-now") {
        // Without waiting for the pipeline: shows the progress bar and the UI while it runs.
        screenshots_.push_back({argument(c, 1), -1});
    } else if (w == "print") {
        print_state();
    } else if (w == "layout") {
        print_layout();
    } else {
        return std::nullopt;
    }
    return true;
}

void App::print_layout() const {
    for (int i = 0; i < view_.pane_count; ++i) {
        const Rect& r = view_.panes[i].rect;
        std::cout << "layout pane" << i + 1 << " " << int(r.x) << " " << int(r.y) << " " << int(r.w) << " " << int(r.h)
                  << "\n";
    }
    for (const auto& [name, r] : view_.widgets)
        std::cout << "layout " << name << " " << int(r.x) << " " << int(r.y) << " " << int(r.w) << " " << int(r.h)
                  << "\n";
    std::cout << std::flush;
}

// wait, waitpicks N, waitmesh NAME, waitrunning STAGE, waitdone STAGE: true once their condition holds (the
// last four also after kWaitLimit).
std::optional<bool> App::wait_command(const ScriptCommand& c) {
    const std::string& w = c.words[0];
    const bool idle = !runner_.busy();
    if (w == "wait") return idle;
    const bool waited_enough = wait_frames_ > 0 && std::chrono::steady_clock::now() - wait_start_ > kWaitLimit;
    if (w == "waitpicks") return (doc_ && int(doc_->cut.picks().size()) >= number(c, 1)) || waited_enough;
    if (w == "waitmesh") {  // until the open mesh's path ends with NAME (one opened by real input)
        const std::string& name = argument(c, 1);
        const std::string path = doc_ ? doc_->path : "";
        return (path.size() >= name.size() && path.compare(path.size() - name.size(), name.size(), name) == 0) || waited_enough;
    }
    if (w != "waitrunning" && w != "waitdone") return std::nullopt;
    const auto s = stage_from_name(argument(c, 1));
    if (!s) throw std::invalid_argument("unknown stage");
    const bool done = idle && doc_ && doc_->records[int(*s)].state == StageState::Done;
    // waitrunning: until the job is at STAGE (or done with it), for edits during a run
    const bool running = w == "waitrunning" && !idle && runner_.running_stage() == int(*s);
    return running || done || waited_enough;
}

// The cut, the pipeline and files: mostly actions, as the sidebar's buttons make them.
std::optional<bool> App::document_command(const ScriptCommand& c, Actions& actions) {
    using T = Action::Type;
    const std::string& w = c.words[0];
    const bool idle = !runner_.busy();
    if (w == "pick")
        for (size_t i = 1; i < c.words.size(); ++i) actions.push_back(make_action(T::PickVertex, number(c, i)));
    else if (w == "preview") {
        // What the mouse would show hovering vertex V: the path from the last pick.
        if (!doc_ || !doc_->cut.drawing()) throw std::invalid_argument("no open polyline");
        view_.preview_path = doc_->graph->shortest_path(doc_->cut.last_pick(), number(c, 1));
        scene_->set_preview(*doc_, view_.preview_path);
        view_.preview_rest_frames = 0;
        view_.preview_checked = false;
    } else if (w == "newpath") actions.push_back(make_action(T::NewPolyline));
    else if (w == "undo") actions.push_back(make_action(T::Undo));
    else if (w == "redo") actions.push_back(make_action(T::Redo));
    else if (w == "clear") actions.push_back(make_action(T::ClearCut));
    else if (w == "autocut") {
        // `auto` (or 0): landmarks chosen from the shape; `holes` after it: every hole joined to
        // the outer loop too. The sidebar's controls show what the cut used.
        if (c.words.size() > 3 || (c.words.size() == 3 && c.words[2] != "holes"))
            throw std::invalid_argument("autocut N|auto [holes], got '" + c.words.back() + "'");
        view_.auto_cut_landmarks = c.words.size() > 1 && c.words[1] == "auto" ? 0 : number(c, 1);
        view_.auto_cut_holes = c.words.size() == 3;
        actions.push_back(auto_cut_action(view_.auto_cut_landmarks, view_.auto_cut_holes));
    } else if (w == "run" || w == "step" || w == "reset") {
        if (!idle) return false;
        actions.push_back(make_action(w == "run" ? T::Run : w == "step" ? T::Step : T::Reset));
    } else if (w == "cancel") actions.push_back(make_action(T::Cancel));
    else if (w == "open") actions.push_back(replacing(make_action(T::OpenMesh, -1, argument(c, 1))));
    else if (w == "loadcut") actions.push_back(make_action(T::LoadCut, -1, argument(c, 1)));
    else if (w == "savecut") actions.push_back(replacing(make_action(T::SaveCut, -1, argument(c, 1))));
    else if (w == "export") {
        // export FILE [STAGE] [none|qc|area]
        const auto s = c.words.size() > 2 ? stage_from_name(c.words[2]) : std::nullopt;
        if (c.words.size() > 2 && !s) throw std::invalid_argument("unknown stage " + c.words[2]);
        if (c.words.size() > 3) view_.export_heatmap = one_of("export colours", c.words[3], {"none", "qc", "area"});
        actions.push_back(replacing(make_action(T::Export, s ? int(*s) : -1, argument(c, 1))));  // -1: the final stage
    } else if (w == "drop") {
        // The path a file dropped on the window takes (glfwSetDropCallback).
        std::vector<const char*> paths;
        for (size_t i = 1; i < c.words.size(); ++i) paths.push_back(c.words[i].c_str());
        on_drop(int(paths.size()), paths.data());
    } else if (w == "fit") actions.push_back(make_action(T::FitAll));
    else return std::nullopt;
    return true;
}

// Panes, cameras and display options: the view state directly.
std::optional<bool> App::view_command(const ScriptCommand& c) {
    const std::string& w = c.words[0];
    if (w == "panes") {
        const int n = number(c, 1);
        if (n != 1 && n != 2 && n != 4) throw std::invalid_argument("panes 1|2|4");
        set_pane_count(view_, n);
    } else if (w == "stage") {
        const int p = pane_index(c, view_.pane_count);
        const auto s = stage_from_name(argument(c, 2));
        if (!s) throw std::invalid_argument("unknown stage " + c.words[2]);
        view_.panes[p].stage = *s;
        view_.panes[p].fit_uv_pending = true;
    } else if (w == "view") {
        const int p = pane_index(c, view_.pane_count);
        view_.panes[p].view = one_of("view", argument(c, 2), {"3d", "uv"}) ? PaneView::UV : PaneView::Surface3D;
        view_.panes[p].fit_uv_pending = true;
    } else if (w == "color") {
        view_.color = ColorMode(one_of("color", argument(c, 1), {"checker", "qc", "area", "angle"}));
    } else if (w == "plot") {
        view_.plot_request = one_of("plot", argument(c, 1), {"histogram", "area", "angle"});
    } else if (w == "wireframe") view_.wireframe = on_off(c);
    else if (w == "marks") view_.mark_faults = on_off(c);
    else if (w == "flat") view_.flat_shading = on_off(c);
    else if (w == "lock") view_.lock_range = on_off(c);
    else if (w == "qclog") view_.qc_log = on_off(c);
    else if (w == "cuttool") view_.cut_tool = on_off(c);
    else if (w == "rerun") view_.auto_run = on_off(c);  // the sidebar's "re-run after edits"
    else if (w == "help") view_.show_help = on_off(c);
    else if (w == "openui") {
        view_.show_open = true;
        if (c.words.size() > 1) view_.open_path = c.words[1];
    } else if (w == "cells") view_.checker_cells = real(c, 1, 4.0f, 120.0f);  // the slider's range
    else if (w == "style") view_.checker_style = one_of("style", argument(c, 1), {"checker", "grid"});
    else if (w == "orbit") {
        const int p = pane_index(c, view_.pane_count);
        view_.panes[p].camera3d.rotate(real(c, 2, -3600.0f, 3600.0f), real(c, 3, -3600.0f, 3600.0f));
    } else if (w == "zoom") {
        PaneState& pane = view_.panes[pane_index(c, view_.pane_count)];
        const float factor = real(c, 2, 1e-3f, 1e3f);
        if (pane.view == PaneView::UV) {  // about the pane's middle, as the wheel does about the mouse
            pane.camera2d.zoom(factor, glm::vec2(0), pane.rect.w / std::max(pane.rect.h, 1.0f));
            pane.moved_uv = true;
        } else pane.camera3d.zoom(factor);
    } else return std::nullopt;
    return true;
}

// set KEY VALUE: the document's pipeline options with one changed, as a SetParams action.
Action App::set_command(const ScriptCommand& c) const {
    if (!doc_) throw std::invalid_argument("no mesh");
    PipelineParams p = doc_->params;
    const std::string& key = argument(c, 1);
    const std::string& v = argument(c, 2);
    const std::string what = "set " + key;
    const std::vector<std::string> off_on{"off", "on"};
    if (key == "holes") p.holes = Holes(one_of(what, v, {"natural", "fill"}));
    else if (key == "weights") p.weights = Weights(one_of(what, v, {"cotan", "mean-value"}));
    else if (key == "tensor") p.tensor = Tensor(one_of(what, v, {"inverse", "literal"}));
    else if (key == "fixed-qh") p.fixed_qh = one_of(what, v, off_on);
    else if (key == "spacing") p.spacing = Spacing(one_of(what, v, {"arc-length", "uniform", "sqrt-length"}));
    else if (key == "refine") {
        p.refine_iterations = integer(v);
        if (p.refine_iterations < 0 || p.refine_iterations > 1000) throw std::invalid_argument(what + " 0..1000, got " + v);
    }
    else if (key == "refine-from")
        p.refine_from = one_of(what, v, {"free-conformal", "free-qh"}) ? Stage::FreeQH : Stage::FreeConformal;
    else if (key == "repair") p.repair = one_of(what, v, off_on);
    else if (key == "repair-polish") p.repair_polish = one_of(what, v, off_on);
    else if (key == "repair-whole-chart") p.repair_whole_chart = WholeChartGoal(one_of(what, v, {"settled", "input"}));
    else if (key == "repair-from") {
        const int k = one_of(what, v, {"auto", "circle", "free-conformal", "free-qh", "fixed-qh", "refined"});
        p.repair_from = k == 0 ? std::nullopt : std::optional<Stage>(Stage(k - 1));
    } else
        throw std::invalid_argument(
            "set holes|weights|tensor|fixed-qh|spacing|refine|refine-from|repair|repair-from|repair-polish|"
            "repair-whole-chart VALUE");
    Action a = make_action(Action::Type::SetParams);
    a.params = p;
    return a;
}

}  // namespace bfree::viewer
