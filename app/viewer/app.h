#pragma once
// The viewer application: window, frame loop, input, actions, headless scripts.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

#include "app/render/gl.h"
#include "app/viewer/actions.h"
#include "app/viewer/document.h"
#include "app/viewer/heatmap.h"
#include "app/viewer/options.h"
#include "app/viewer/pipeline_runner.h"
#include "app/viewer/scene.h"
#include "app/viewer/script.h"
#include "app/viewer/view_state.h"

namespace bfree::viewer {

class App {
  public:
    explicit App(ViewerOptions options);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;
    // Runs until the window closes (or the headless script ends). Returns the exit code.
    int run();

    // GLFW callbacks (through the window user pointer; no globals).
    void on_scroll(double dy) { scroll_ += float(dy); }
    void on_key(int key, int action, int mods) {
        if (action != GLFW_PRESS) return;
        key_taps_.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
        typed_.push_back({false, 0, key_taps_.back()});
    }
    void on_char(unsigned codepoint) { typed_.push_back({true, codepoint, {}}); }
    void on_drop(int count, const char** paths);

  private:
    bool create_window();
    void init_imgui();
    void load_initial();
    void load_sibling_cut();
    bool prepare_script();
    std::pair<double, double> loop_pass();
    void frame(Actions& actions);
    void hold_quick_taps();
    void handle_mouse(Actions& actions);
    void handle_keys(Actions& actions);
    void update_hover(const PaneState& pane, const glm::vec2& mouse);
    void check_preview();  // topology with the hovered path, once the mouse rests
    void apply(const Action& action);
    void apply_cut_action(const Action& action);
    void open_file(const Action& action);
    void start_document();  // after a load: run the stages, or say what the mesh needs first
    void show_file_map_panes();
    void restore_panes_after_file_map();
    void add_recent(const std::string& path);
    void cut_edited(bool whole_cut = false);
    void log_annulus_wait(const std::string& level);  // whole_cut: loaded or automatic, not drawn pick by pick
    void submit(PipelineJob job);
    void export_map(const Action& action, Stage stage);
    bool may_write(const std::vector<std::string>& paths, const Action& action);
    void run_pipeline(PipelineJob::Mode mode);
    void set_params(const PipelineParams& params);
    void show_new_final_stage(const PipelineParams& before, const PipelineParams& after);
    void poll_runner();
    void refresh_statistics();
    void take_screenshots();
    void pace(double seconds, double render_seconds);
    void log(const std::string& message);
    int pane_at(const glm::vec2& p) const;
    void step_pane_stage(PaneState& pane, int direction);
    void ask(const Action& action, const std::string& yes, const std::string& question);
    glm::vec2 to_ndc(const PaneState& pane, const glm::vec2& p) const;
    std::string fault_under(const PaneState& pane, const glm::vec2& mouse) const;
    std::optional<int> vertex_under(const PaneState& pane, const glm::vec2& mouse) const;

    // Headless scripts.
    bool script_running() const { return script_pos_ < script_.size(); }
    void script_step(Actions& actions);
    bool run_command(const ScriptCommand& cmd, Actions& actions);
    std::optional<bool> output_command(const ScriptCommand& cmd);
    std::optional<bool> wait_command(const ScriptCommand& cmd);
    std::optional<bool> document_command(const ScriptCommand& cmd, Actions& actions);
    std::optional<bool> view_command(const ScriptCommand& cmd);
    Action set_command(const ScriptCommand& cmd) const;
    void print_state() const;
    void print_ranges() const;
    void log_file_notes();  // what reading the open mesh found, in the Messages list
    void print_layout() const;

    ViewerOptions options_;
    GLFWwindow* window_ = nullptr;
    bool imgui_ready_ = false;
    // Options changed while a job had the pipeline: applied to it when it comes back, so the
    // stages before the change are kept (a rebuild had recomputed all 6).
    bool params_pending_ = false;
    bool colorbar_shown_ = false;  // with the last frame's colour mode
    std::optional<int> panes_before_file_map_;  // the pane count to restore after a file map
    std::optional<Stage> pane_before_follow_;    // the last pane's stage before it followed the repair
    ImVector<ImWchar> font_ranges_;
    ViewState view_;
    std::unique_ptr<Document> doc_;
    int next_generation_ = 1;
    PipelineRunner runner_;
    std::unique_ptr<Scene> scene_;  // GL objects: created once the context exists
    HeatmapRanges ranges_;
    FaceSequenceCurves curves_;
    int statistics_revision_ = -1, statistics_generation_ = -1;
    float scroll_ = 0;
    // Keys pressed since the last frame: ImGui 1.86 sees a key only while it is down at a frame,
    // and at 170 ms a frame (4 panes, llvmpipe) a 0.1 s tap of M was lost 1 time in 10.
    struct KeyTap {
        int key;
        bool ctrl, shift;  // held when the key went down
    };
    std::vector<KeyTap> key_taps_;
    // Taps of text-editing keys that came and went between two frames, shown to ImGui as held
    // down for a frame each (hold_quick_taps): the one this frame, and those after it.
    std::optional<KeyTap> held_tap_;
    // Keys and typed characters in the order they came (GLFW's callbacks): a character typed
    // after such a tap reaches ImGui only after the tap's frame (typed right after a quick
    // Ctrl+A, it had gone in first and then been selected and replaced).
    struct Typed {
        bool is_char;
        unsigned codepoint;
        KeyTap tap;
    };
    std::vector<Typed> typed_;   // since the last frame
    std::vector<Typed> queued_;  // waiting: text-editing taps and the characters after them
    std::vector<std::string> dropped_;
    std::vector<std::pair<std::string, int>> screenshots_;  // path, pane (-1 window); this frame

    std::vector<ScriptCommand> script_;
    size_t script_pos_ = 0;
    int settle_frames_ = 0;     // frames to render before the next command
    int timed_frames_ = 0;      // `frames N` left to render
    static constexpr int kSpinAll = 4, kSpinNone = -1;
    int spin_pane_ = kSpinNone;  // `spin`: the pane turning during timed frames
    double timed_ms_ = 0;
    int timed_count_ = 0;
    int wait_frames_ = 0;       // frames spent in the current waiting command
    int frames_since_results_ = 1 << 20;  // since a run's outcome was adopted (poll_runner)
    std::chrono::steady_clock::time_point wait_start_;
    int exit_code_ = 0;
};

}  // namespace bfree::viewer
