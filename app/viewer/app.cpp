#include "app/viewer/app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/io/export_file.h"
#include "app/io/file_set.h"
#include "app/io/gltf_import.h"
#include "app/io/mesh_loader.h"
#include "app/io/report.h"
#include "app/render/screenshot.h"
#include "app/viewer/panels.h"
#include "app/viewer/recent_files.h"
#include "core/cut/cut_io.h"
#include "core/mesh/mesh_io.h"

namespace bfree::viewer {
namespace {

constexpr double kFrameSeconds = 1.0 / 60.0;  // swap interval does not throttle under Xvfb
// While the pipeline runs and nothing is dragged, frames only show its progress, and drawing
// may take this share of the time at most (but a progress frame comes at least every
// kBusyFrameWait seconds): the cores are the solves'. Under llvmpipe a frame of
// lion is 22-33 ms of CPU, and lion's repair took 0.66-0.99 s in the viewer at up to 60 frames a
// second, 0.56-0.69 s at 15 and 0.29-0.36 s at 1 (the CLI: 0.32 s). With a GPU a frame takes a
// millisecond or two, and the progress bar stays smooth. Input and the job's end end the wait.
constexpr double kBusyFrameShare = 0.05;
constexpr double kBusyFrameWait = 0.25;
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

App* app_of(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

std::optional<Stage> stage_arg(const std::string& s) {
    if (auto st = stage_from_name(s)) return st;
    if (s.size() == 1 && s[0] >= '0' && s[0] <= '3') return Stage(s[0] - '0');
    return std::nullopt;
}

std::optional<ColorMode> color_arg(const std::string& s) {
    if (s == "checker") return ColorMode::Checker;
    if (s == "qc") return ColorMode::QC;
    if (s == "area") return ColorMode::Area;
    if (s == "angle") return ColorMode::Angle;
    return std::nullopt;
}

}  // namespace

App::App(ViewerOptions options) : options_(std::move(options)) {
    view_.pane_count = options_.panes;
    for (int i = 0; i < 4; ++i) view_.panes[i].stage = Stage(i);
    if (auto s = stage_arg(options_.stage))
        for (int i = 0; i < 4; ++i) view_.panes[i].stage = Stage(std::min(int(*s) + i, kNumStages - 1));
    if (auto c = color_arg(options_.color)) view_.color = *c;
}

App::~App() {
    if (imgui_ready_) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    scene_.reset();  // GL objects go before the context
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

bool App::create_window() {
    if (!glfwInit()) {
        std::cerr << "bfree-view: cannot initialise GLFW (no display? run under xvfb-run -a)\n";
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    window_ = glfwCreateWindow(options_.width, options_.height, "bfree-view", nullptr, nullptr);
    if (!window_) {
        std::cerr << "bfree-view: cannot create an OpenGL 3.3 core window\n";
        return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    // Headless, Xvfb's pointer starts mid-screen, over a pane or the histogram, whose hover
    // tooltip then showed in every screenshot; the window's corner hovers nothing. (Scripts that
    // drive the mouse with xdotool move it themselves.)
    if (options_.headless()) glfwSetCursorPos(window_, 0.0, 0.0);
    // Below about 960 by 600 four panes have no room between their headers and colorbars.
    if (!options_.headless()) glfwSetWindowSizeLimits(window_, 960, 600, GLFW_DONT_CARE, GLFW_DONT_CARE);
    glfwSetWindowUserPointer(window_, this);
    // Set before ImGui installs its callbacks, which chain to these.
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { app_of(w)->on_scroll(dy); });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) { app_of(w)->on_key(key, action, mods); });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int n, const char** p) { app_of(w)->on_drop(n, p); });
    return true;
}

void App::init_imgui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the working directory; the layout is fixed anyway
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.FrameRounding = 3.0f;
    style.ItemSpacing.y = 3.0f;  // the sidebar fits 800 pixels without scrolling
    style.FramePadding.y = 2.0f;
    if (std::filesystem::exists(kFontPath)) {
        ImFontGlyphRangesBuilder builder;
        builder.AddRanges(io.Fonts->GetGlyphRangesDefault());
        builder.AddChar(0x2713);  // check mark of "disk ✓"
        builder.BuildRanges(&font_ranges_);  // the atlas keeps a pointer to it
        io.Fonts->AddFontFromFileTTF(kFontPath, 15.0f, nullptr, font_ranges_.Data);
    }
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    // After ImGui's: characters go to it through hold_quick_taps, in order with the key taps.
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) { app_of(w)->on_char(c); });
    ImGui_ImplOpenGL3_Init("#version 330 core");
    imgui_ready_ = true;
}

void App::on_drop(int count, const char** paths) {
    for (int i = 0; i < count; ++i) dropped_.push_back(paths[i]);
}

void App::log(const std::string& text) {
    // A message of 40 KB (a glTF error quoting its data URI) had overflowed ImGui's 16-bit draw
    // list and aborted the viewer: the middle of a long one is left out.
    constexpr size_t kHead = 400, kTail = 150;
    std::string message = text;
    if (text.size() > kHead + kTail + 40) {
        auto at_char = [&](size_t i) {  // back to the start of a UTF-8 character
            while (i > 0 && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) --i;
            return i;
        };
        const size_t head = at_char(kHead), tail = at_char(text.size() - kTail);
        message = text.substr(0, head) + " [... " + std::to_string(tail - head) + " bytes ...] " + text.substr(tail);
    }
    view_.messages.push_back(message);
    ++view_.messages_logged;
    // The Messages list can be below the fold: errors and warnings also show over the panes.
    if (message.rfind("error", 0) == 0 || message.rfind("warning", 0) == 0) {
        view_.alerts_unseen = view_.alert.empty() ? 0 : view_.alerts_unseen + 1;
        view_.alert = message;
    }
    // A batch run learns of a failed load, cut, export or run in its script, not only of a
    // refused line (each an error the window shows; the script goes on, as a user would).
    if (options_.headless() && message.rfind("error", 0) == 0 && exit_code_ == 0) exit_code_ = 1;
    if (view_.messages.size() > 200) view_.messages.erase(view_.messages.begin());
    std::cout << "[bfree-view] " << message << std::endl;
}

namespace {

// Where a mesh's own cut is looked for, and what Save offers for it.
std::string sibling_cut_path(const std::string& mesh) { return std::filesystem::path(mesh).replace_extension(".cut").string(); }

// `path`, or where a file of that name exists, the first free "stem-2.ext", "stem-3.ext"...:
// F12 twice had overwritten the first screenshot without a word. Absolute, for the message.
std::string unused_path(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path p = fs::absolute(path, ec);
    if (path.empty() || ec) return path;  // the save says what is wrong
    if (!fs::exists(p)) return p.string();
    for (int k = 2;; ++k) {
        const fs::path q = p.parent_path() / (p.stem().string() + "-" + std::to_string(k) + p.extension().string());
        if (!fs::exists(q)) return q.string();
    }
}

}  // namespace

void App::submit(PipelineJob job) {
    if (!runner_.submit(std::move(job))) log("the pipeline is busy; try again when it is done");
}

void App::load_initial() {
    const std::string mesh = options_.mesh.empty() ? std::string(BFREE_ASSET_DIR) + "/bunny.off" : options_.mesh;
    if (!options_.headless()) view_.recent = load_recent_files();
    try {
        doc_ = load_document(mesh, "");
        doc_->generation = next_generation_++;
        add_recent(mesh);
        log_file_notes();
        if (!options_.cut.empty()) {
            load_cut(*doc_, options_.cut);
            add_recent(options_.cut);
            view_.cut_path = options_.cut;
        } else if (!options_.no_cut) {
            load_sibling_cut();
        } else {
            if (doc_->cut_from_seams) drop_file_seams(*doc_);  // no cut at all, as asked
            view_.cut_path = sibling_cut_path(doc_->path);  // Save offers the name a later open finds (not "cut.txt")
        }
    } catch (const std::exception& e) {
        log(std::string("error: ") + e.what());
        // A batch run (screenshots of a list of meshes) learns that this one did not load; the
        // window shows the error as ever, and the screenshot is still written.
        if (options_.headless()) exit_code_ = 2;
    }
    if (doc_) start_document();
}

void App::log_file_notes() {
    for (const std::string& note : doc_->file_notes) log("note: " + file_name_of(doc_->path) + ": " + note);
}

// MESH.cut beside the mesh comes with it (the default bunny's cut, or one saved there: Save
// offers that name), so that a mesh opens the same way however it is named. A file's own UV
// seams win; a cut that does not fit is an error, and the mesh stays loaded without it.
void App::load_sibling_cut() {
    namespace fs = std::filesystem;
    view_.cut_path = sibling_cut_path(doc_->path);
    std::error_code ec;
    if (!doc_->file_map.empty() || !fs::exists(view_.cut_path, ec)) return;
    try {
        load_cut(*doc_, view_.cut_path);
        log("cut from " + fs::path(view_.cut_path).filename().string() + " beside the mesh (" +
            std::to_string(doc_->check.cut_edges) + " edges)");
    } catch (const std::exception& e) {
        log(std::string("error: ") + e.what() + " (the cut file beside the mesh; the mesh is loaded without it)");
    }
}

void App::start_document() {
    if (!doc_->file_map.empty()) {
        log("showing the " + doc_->file_map + "; Run (R) computes the stages" +
            (doc_->cut_from_seams ? " (cut along the file's " + std::to_string(doc_->check.cut_edges) + " seam edges)" : ""));
        show_file_map_panes();
    } else if (annulus_collapses(*doc_)) {
        log_annulus_wait("warning: cut: ");
    } else if (doc_->check.is_disk) submit(rebuild_job(*doc_));
    else if (doc_->check.pieces > 1) log("error: " + doc_->path + ": " + doc_->check.message);  // no cut helps
    else log("cut it open: cut tool (C) and click vertices, Auto cut, or load a cut file");
}

// The file's one map on the surface and as its layout, side by side: four panes of the same
// map had said nothing more. The panes come back once a run gives the stages.
void App::show_file_map_panes() {
    if (!panes_before_file_map_) panes_before_file_map_ = view_.pane_count;
    set_pane_count(view_, 2);
    view_.panes[0].view = PaneView::Surface3D;
    view_.panes[1].view = PaneView::UV;
}

void App::restore_panes_after_file_map() {
    if (!panes_before_file_map_ || !doc_->file_map.empty()) return;
    set_pane_count(view_, *panes_before_file_map_);
    view_.panes[1].view = PaneView::Surface3D;
    panes_before_file_map_.reset();
}

void App::add_recent(const std::string& path) {
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    remember_recent(view_.recent, absolute);
    if (options_.headless()) return;  // tests leave the user's config alone
    const std::string error = save_recent_files(view_.recent);
    if (!error.empty()) log("error: " + error);
}

void App::open_file(const Action& action) {
    const std::string& path = action.text;
    if (!is_loadable_mesh(path)) {
        // Not a mesh: a cut for the mesh on screen. (A dropped PNG had been read as a cut file.)
        const std::string kept = doc_ ? " (the current mesh stays loaded)" : "";
        if (!is_cut_file_name(path))
            log("error: " + path + ": neither a mesh nor a cut file by its name (meshes: .obj .off .ply .stl .glb .gltf; cuts: " +
                kCutExtensions + ")" + kept);
        else if (!doc_) log("error: " + path + ": a cut file; open a mesh first");
        else apply_cut_action(make_action(Action::Type::LoadCut, -1, path));
        return;
    }
    if (doc_ && unsaved_cut(*doc_) && !action.replace) {  // minutes of cutting, gone without a word
        ask(action, "Discard",
            "The cut drawn on " + std::filesystem::path(doc_->path).filename().string() +
                " is not saved (Save keeps it). Discard it and open " + std::filesystem::path(path).filename().string() + "?");
        return;
    }
    try {
        auto doc = load_document(path, "");
        // No cut joins separate pieces: such a file would replace the session by nothing usable.
        if (doc_ && doc->check.pieces > 1 && doc->file_map.empty()) {  // its own UV map is still shown
            log("error: " + path + ": " + doc->check.message + " (the current mesh stays loaded)");
            return;
        }
        doc->generation = next_generation_++;
        // The Pipeline options stay as set (a new mesh had reset them unseen, and a pane on the
        // repaired stage had shown "skipped").
        if (doc_) doc->params = doc_->params;
        doc_ = std::move(doc);
        runner_.cancel();
        for (auto& p : view_.panes) p.fit_pending = p.fit_uv_pending = p.face_pending = true;
        view_.alert.clear();
        view_.confirm.reset();  // a question about the mesh before is moot
        load_sibling_cut();
        log("opened " + path + " (" + doc_->check.message + ")");
        log_file_notes();
        add_recent(path);
        start_document();
    } catch (const std::exception& e) {
        log(std::string("error: ") + e.what() + (doc_ ? " (the current mesh stays loaded)" : ""));
    }
}

// An annulus cut with its hole free: no run (it would be refused), the fix named instead.
void App::log_annulus_wait(const std::string& level) { log(level + annulus_advice(*doc_) + " (the pipeline waits)"); }

void App::cut_edited(bool whole_cut) {
    const bool was_current = doc_->results_cut_revision == doc_->cut_revision;  // before this edit
    cut_changed(*doc_);
    view_.preview_path.clear();
    scene_->set_preview(*doc_, {});
    // A cut loaded or made at once that is no disk is a warning, shown over the panes (the reason
    // had been below the sidebar's fold); a cut being drawn is no disk until its last pick.
    const std::string level = whole_cut ? "warning: cut: " : "cut: ";
    if (!doc_->check.is_disk) {
        log(level + doc_->check.message + " (the pipeline waits for a disk)");
        return;
    }
    if (annulus_collapses(*doc_)) {  // the run would refuse it
        log_annulus_wait(level);
        return;
    }
    if (!runner_.busy() && cut_matches_results(*doc_)) {
        // Said where an undo came back to it, not where a pick added no edge (a new path's first).
        if (!was_current) log("cut: the one the results on screen were computed on, so they are current again");
        return;
    }
    if (view_.auto_run) submit(rebuild_job(*doc_));
}

void App::apply_cut_action(const Action& a) {
    Document& d = *doc_;
    try {
        switch (a.type) {
            case Action::Type::LoadCut:
                load_cut(d, a.text);
                log("loaded cut " + a.text);
                add_recent(a.text);
                break;
            case Action::Type::SaveCut:
                if (!may_write({a.text}, a)) return;
                save_cut(d, a.text);
                d.saved_cut_revision = d.cut_revision;
                log("saved cut to " + std::filesystem::absolute(a.text).string());
                return;
            case Action::Type::PickVertex:
                if (a.index < 0 || a.index >= d.mesh.num_vertices()) throw std::invalid_argument("no vertex " + std::to_string(a.index));
                if (!d.cut.pick(a.index, *d.graph)) {
                    log("vertex " + std::to_string(a.index) + " cannot be reached from the last pick");
                    return;
                }
                break;
            case Action::Type::NewPolyline: d.cut.new_polyline(); return;
            case Action::Type::Undo: if (!d.cut.undo()) return; break;
            case Action::Type::Redo: if (!d.cut.redo()) return; break;
            case Action::Type::ClearCut: d.cut.clear(); break;
            case Action::Type::AutoCut: log("auto cut: " + auto_cut(d, a.index, a.cut_holes)); break;
            default: return;
        }
    } catch (const std::exception& e) {
        log(std::string("error: ") + e.what());
        return;
    }
    cut_edited(a.type == Action::Type::LoadCut || a.type == Action::Type::AutoCut);
}

void App::apply(const Action& a) {
    using T = Action::Type;
    switch (a.type) {
        case T::OpenMesh: open_file(a); return;
        case T::Screenshot: screenshots_.push_back({unused_path(a.text), a.index}); return;
        case T::FitAll: for (auto& p : view_.panes) p.fit_pending = p.fit_uv_pending = true; return;
        case T::Cancel: runner_.cancel(); return;
        default: break;
    }
    if (!doc_) return;
    switch (a.type) {
        case T::Run: run_pipeline(PipelineJob::Mode::RunAll); break;
        case T::Step: run_pipeline(PipelineJob::Mode::Step); break;
        case T::Reset:
            if (!doc_->file_map.empty() || !doc_->pipeline) log("reset: no stage computed yet, nothing to reset");
            else reset_stages(*doc_), log("reset: every stage stale; Run (R) or Step (S) computes them again");
            break;
        case T::Export: export_map(a, a.index < 0 ? final_stage(*doc_) : Stage(a.index)); break;
        case T::SetParams: set_params(a.params); break;
        default: apply_cut_action(a); break;
    }
}

// Run or Step: goes on from the pipeline on screen, or cuts afresh where the cut changed since
// (it had gone on with the old cut and said "every stage was up to date").
void App::run_pipeline(PipelineJob::Mode mode) {
    if (!doc_->check.is_disk) {
        log("error: not run: " + doc_->check.message +
            (doc_->check.pieces > 1 ? "" : " (cut tool (C), Auto cut, or Load a cut)"));
        return;
    }
    const bool cut_changed = doc_->result_revision > 0 && doc_->results_cut_revision != doc_->cut_revision;
    if (!cut_changed || !doc_->pipeline) {
        submit(continue_job(*doc_, mode));
        return;
    }
    PipelineJob job = rebuild_job(*doc_);
    job.mode = mode;
    submit(std::move(job));
}

void App::set_params(const PipelineParams& params) {
    const PipelineParams before = doc_->params;
    doc_->params = params;
    show_new_final_stage(before, params);
    if (runner_.busy()) {  // the running job has the pipeline: stop it, then go on from it
        params_pending_ = true;
        runner_.cancel();
        return;
    }
    if (doc_->pipeline) doc_->pipeline->set_params(params);
    // A mesh that still needs a cut says so in its panes; an option change waits for the cut.
    if (!view_.auto_run || !doc_->check.is_disk) return;
    if (annulus_collapses(*doc_)) {
        log_annulus_wait("warning: cut: ");
        return;
    }
    // A cut edited since the results (one that waited: an annulus) is cut again, not the old one.
    const bool same_cut = doc_->results_cut_revision == doc_->cut_revision;
    submit(doc_->pipeline && same_cut ? continue_job(*doc_, PipelineJob::Mode::RunAll) : rebuild_job(*doc_));
}

// Turning the refinement or the repair on asks for a map the four paper stages do not show: the
// last pane shows it, and shows what it showed before when they are turned off again (unless
// the user chose another stage for it meanwhile).
void App::show_new_final_stage(const PipelineParams& before, const PipelineParams& after) {
    const Stage was = before.last_stage(), now = after.last_stage();
    PaneState& pane = view_.panes[view_.pane_count - 1];
    const bool beyond_paper = was >= Stage::Refined || now >= Stage::Refined;  // stage 3 off: panes stay
    if (was == now || !beyond_paper || (now < Stage::Refined && pane.stage != was)) return;
    if (!pane_before_follow_ || pane.stage < Stage::Refined) pane_before_follow_ = pane.stage;
    pane.stage = now >= Stage::Refined ? now : *pane_before_follow_;
    if (now < Stage::Refined) pane_before_follow_.reset();
    pane.fit_uv_pending = true;
}

// Writing over the open mesh is refused; over other files, a click asks first (Replace /
// Cancel), while a script command does as told (Action::replace). True when the write may go
// ahead now. Measured against a helper's review: Save cut had replaced the open mesh by a cut
// file, and a second export of b.gltf the first one's b.png, without a word.
bool App::may_write(const std::vector<std::string>& paths, const Action& action) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::string existing;
    const std::vector<std::string> mesh_reads = gltf_external_files(doc_->path);
    for (const std::string& p : paths) {
        if (!fs::exists(p, ec)) continue;
        if (fs::equivalent(p, doc_->path, ec)) {
            log("error: not written: " + p + " is the open mesh; choose another name");
            return false;
        }
        for (const std::string& read : mesh_reads)  // its .bin, its images
            if (fs::exists(read, ec) && fs::equivalent(p, read, ec)) {
                log("error: not written: " + p + " is a file of the open mesh " + doc_->path + "; choose another name");
                return false;
            }
        existing += (existing.empty() ? "" : ", ") + fs::path(p).filename().string();
    }
    if (existing.empty() || action.replace) return true;
    ask(action, "Replace", "Replace " + existing + " in " + fs::absolute(paths[0]).parent_path().string() + "?");
    return false;
}

// The question over the panes; its `yes` button applies `action` again, agreed to.
void App::ask(const Action& action, const std::string& yes, const std::string& question) {
    view_.confirm = action;
    view_.confirm->replace = true;
    view_.confirm_yes = yes;
    view_.confirm_question = question;
}

void App::export_map(const Action& action, Stage stage) {
    const std::string& path = action.text;
    if (const std::string why = export_refusal(*doc_, stage); !why.empty()) {
        log("error: not exported: " + why);
        return;
    }
    try {
        nlohmann::json options = to_json(doc_->params);
        options["final"] = stage_name(stage);
        const ExportInput input = export_input(doc_->mesh, doc_->disk, doc_->records, stage, options, doc_->path);
        if (!may_write(export_file_paths(path), action)) return;
        ExportOptions o;
        o.all_stages_uv = view_.export_all_uv;
        // The texture's squares as the panes show them: both frame the layout's larger side.
        o.checkers = std::clamp(int(std::lround(view_.checker_cells)), 1, o.texture_size);
        o.heatmap = view_.export_heatmap == 1 ? Heatmap::Qc : view_.export_heatmap == 2 ? Heatmap::Area : Heatmap::None;
        export_file(input, o, path);
        std::string files;
        for (const std::string& f : export_file_paths(path))
            files += (files.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
        const std::string folder = std::filesystem::absolute(path).parent_path().string();
        log(std::string("exported ") + stage_name(stage) + ": " + files + " in " + folder);
        const std::string note = export_precision_note(input, path);
        if (!note.empty()) log("warning: " + note);
    } catch (const std::exception& e) {
        const std::string what = e.what();
        log("error: " + (what.rfind("export", 0) == 0 ? what : "export: " + what));
    }
}

void App::poll_runner() {
    ++frames_since_results_;
    std::optional<PipelineOutcome> out = runner_.poll();
    if (!out || !doc_ || out->tag != doc_->generation) return;
    frames_since_results_ = 0;
    const std::string message = adopt_outcome(*doc_, std::move(*out));
    restore_panes_after_file_map();
    // A run that went through answers an earlier message ("not exported: run first"); a stage's
    // own warnings stay in its notes and the stage list.
    if (message.rfind("error", 0) != 0) view_.alert.clear();
    if (params_pending_) {  // options changed while it ran (SetParams)
        params_pending_ = false;
        if (doc_->pipeline) doc_->pipeline->set_params(doc_->params);
        if (view_.auto_run && doc_->check.is_disk) {
            submit(doc_->pipeline ? continue_job(*doc_, PipelineJob::Mode::RunAll) : rebuild_job(*doc_));
            return;  // "pipeline cancelled" was only the way to the new options
        }
    }
    log(message);
    // Only the layouts refit: the 3D cameras were fitted to the mesh when it opened, and the
    // user may have turned them since (to draw a cut on a closed mesh).
    for (auto& p : view_.panes) p.fit_uv_pending = true;
}

void App::refresh_statistics() {
    // Per document too: a newly opened one counts its revisions from 0 again.
    if (!doc_ || (doc_->generation == statistics_generation_ && doc_->result_revision == statistics_revision_)) return;
    ranges_ = compute_ranges(*doc_);
    curves_ = face_sequence_curves(*doc_, 400);
    statistics_generation_ = doc_->generation;
    statistics_revision_ = doc_->result_revision;
}

int App::pane_at(const glm::vec2& p) const {
    for (int i = 0; i < view_.pane_count; ++i)
        if (view_.panes[i].rect.contains(p)) return i;
    return -1;
}

glm::vec2 App::to_ndc(const PaneState& pane, const glm::vec2& p) const {
    const Rect& r = pane.rect;
    return glm::vec2((p.x - r.x) / r.w * 2.0f - 1.0f, 1.0f - (p.y - r.y) / r.h * 2.0f);
}

// The fault face (flipped, degenerate, boundary crossing) under the mouse in a UV pane, as a
// tooltip's text: inside its triangle, or within 8 px of its centre (a sliver is thinner than a
// pixel); empty when none. Before, face ids were only in the header's tooltip.
std::string App::fault_under(const PaneState& pane, const glm::vec2& mouse) const {
    if (!doc_ || pane.view != PaneView::UV || pane.rect.h <= 0) return "";
    const int k = int(pane.stage);
    const StageRecord& rec = doc_->records[k];
    const Mesh& disk = doc_->disk.mesh;
    if (rec.state != StageState::Done || rec.result.UV.rows() != disk.num_vertices()) return "";
    const float aspect = pane.rect.w / pane.rect.h;
    const glm::vec2 ndc = to_ndc(pane, mouse), p = pane.camera2d.to_world(ndc, aspect);
    const float pixel = glm::length(pane.camera2d.to_world(ndc + glm::vec2(0, 2.0f / pane.rect.h), aspect) - p);
    const StageDiagnostics& d = rec.result.diagnostics;
    std::vector<std::pair<int, const char*>> faults;
    for (int f : d.flipped_faces) faults.push_back({f, "flipped"});
    for (int f : d.degenerate_faces) faults.push_back({f, "degenerate"});
    for (const auto& [f, g] : d.boundary_crossings) faults.push_back({f, "boundary crossing"}), faults.push_back({g, "boundary crossing"});
    int best = -1;
    float best_score = 8.0f * pixel;
    for (size_t i = 0; i < faults.size(); ++i) {
        const int f = faults[i].first;
        if (f < 0 || f >= disk.num_faces()) continue;
        glm::vec2 c[3];
        for (int j = 0; j < 3; ++j) c[j] = scene_->uv_frame(k).uv(rec.result.UV, disk.F(f, j));
        auto side = [&](int j) {
            const glm::vec2 e = c[(j + 1) % 3] - c[j], q = p - c[j];
            return e.x * q.y - e.y * q.x;
        };
        const float s0 = side(0), s1 = side(1), s2 = side(2);
        const bool inside = (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
        const float score = inside ? 0.0f : glm::length(p - (c[0] + c[1] + c[2]) / 3.0f);
        if (score < best_score) best_score = score, best = int(i);
    }
    if (best < 0) return "";
    const int f = faults[best].first;
    char text[160];
    const double qc = doc_->distortion[k].qc.size() > f ? doc_->distortion[k].qc[f] : NAN;
    std::snprintf(text, sizeof text, "face %d: %s, QC %.3g (%s)", f, faults[best].second, qc, stage_name(pane.stage));
    return text;
}

std::optional<int> App::vertex_under(const PaneState& pane, const glm::vec2& mouse) const {
    if (!doc_ || pane.view != PaneView::Surface3D || !scene_->has_mesh()) return std::nullopt;
    const render::Ray ray = pane.camera3d.ray(to_ndc(pane, mouse), pane.rect.w / pane.rect.h);
    const auto hit = doc_->picker->pick(ray.origin, ray.direction);
    if (!hit) return std::nullopt;
    return hit->vertex;
}

void App::update_hover(const PaneState& pane, const glm::vec2& mouse) {
    const int v = vertex_under(pane, mouse).value_or(-1);
    if (v == view_.hovered_vertex) return;
    view_.hovered_vertex = v;
    view_.preview_path.clear();
    if (v >= 0 && doc_->cut.drawing()) view_.preview_path = doc_->graph->shortest_path(doc_->cut.last_pick(), v);
    scene_->set_preview(*doc_, view_.preview_path);
    view_.preview_rest_frames = 0;
    view_.preview_checked = false;
}

void App::check_preview() {
    if (!doc_ || view_.preview_path.size() < 2 || view_.preview_checked || ++view_.preview_rest_frames < 6) return;
    std::vector<std::vector<int>> lines = doc_->cut.polylines();
    lines.push_back(view_.preview_path);
    const CutCheck check = check_cut(doc_->mesh, polyline_edges(lines));
    view_.preview_checked = true;
    view_.preview_is_disk = check.is_disk;
    view_.preview_message = check.message;
}

// ImGui 1.86 reads each key as up or down once a frame, so a key pressed and released between
// two frames never reached a text field: a quick Backspace, Return or Ctrl+A in the Open
// dialog's path at 170 ms a frame (4 panes, llvmpipe). Such a tap of a key that text fields act
// on is shown down for one frame, with the modifiers it went down with, in the order typed: one
// a frame, since a text field acts on one key a frame, and up for a frame before the same key
// again. Typed characters go to ImGui in order with those taps; shortcuts need none of this
// (key_taps_). A key still down that was typed after others still waiting waits too, kept up
// for ImGui until its turn: seen down at once, it had shared a frame with a held Backspace, and
// InputText acts on one of them (a Return typed 0.3 s after two Backspaces was lost under load).
void App::hold_quick_taps() {
    ImGuiIO& io = ImGui::GetIO();
    auto physically_down = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS; };
    auto edits_text = [&](const KeyTap& t) {
        const int* map = io.KeyMap;
        const bool letter = t.key >= GLFW_KEY_A && t.key <= GLFW_KEY_Z;  // Ctrl+A, C, V, X, Y, Z
        return t.key != GLFW_KEY_SPACE && (!letter || t.ctrl) && std::find(map, map + ImGuiKey_COUNT, t.key) != map + ImGuiKey_COUNT;
    };
    int released = -1;
    if (held_tap_ && !physically_down(held_tap_->key)) io.KeysDown[held_tap_->key] = false, released = held_tap_->key;
    held_tap_.reset();
    for (const Typed& t : typed_)
        if (t.is_char || (edits_text(t.tap) && (!physically_down(t.tap.key) || !queued_.empty()))) queued_.push_back(t);
    typed_.clear();
    // The characters up to the first waiting tap now; that tap held in a frame of its own (with
    // Ctrl down, InputText drops the frame's characters), unless its key must be up for a frame
    // first; what follows it from the next frame on.
    size_t k = 0;
    for (; k < queued_.size() && queued_[k].is_char; ++k) io.AddInputCharacter(queued_[k].codepoint);
    if (k == 0 && k < queued_.size() && queued_[k].tap.key != released) {
        held_tap_ = queued_[k].tap;
        io.KeysDown[held_tap_->key] = true;
        ++k;
    }
    queued_.erase(queued_.begin(), queued_.begin() + long(k));
    for (const Typed& t : queued_)
        if (!t.is_char && !(held_tap_ && held_tap_->key == t.tap.key)) io.KeysDown[t.tap.key] = false;
    auto down = [&](int left, int right) { return physically_down(left) || physically_down(right); };
    io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL) || (held_tap_ && held_tap_->ctrl);
    io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT) || (held_tap_ && held_tap_->shift);
}

void App::handle_mouse(Actions& actions) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    const float scroll = scroll_;
    scroll_ = 0;
    if (view_.drag_pane < 0 && io.WantCaptureMouse) return;
    const int hovered = pane_at(mouse);
    if (view_.drag_pane < 0) {
        for (int b = 0; b < 3 && hovered >= 0; ++b) {
            if (!ImGui::IsMouseClicked(b)) continue;
            view_.drag_pane = hovered;
            view_.drag_button = b;
            view_.drag_last = mouse;
            view_.drag_moved = false;
            view_.active_pane = hovered;
        }
    }
    if (hovered >= 0 && scroll != 0) {
        PaneState& p = view_.panes[hovered];
        const float factor = std::pow(1.15f, scroll);
        if (p.view == PaneView::Surface3D) p.camera3d.zoom(factor), p.moved3d = true;
        else p.camera2d.zoom(factor, to_ndc(p, mouse), p.rect.w / p.rect.h), p.moved_uv = true;
    }
    if (view_.cut_tool && hovered >= 0 && view_.drag_pane < 0) update_hover(view_.panes[hovered], mouse);
    view_.hovered_fault = hovered >= 0 && view_.drag_pane < 0 && view_.mark_faults ? fault_under(view_.panes[hovered], mouse) : "";
    if (!view_.hovered_fault.empty()) ImGui::SetTooltip("%s", view_.hovered_fault.c_str());
    if (view_.drag_pane < 0) return;
    PaneState& p = view_.panes[view_.drag_pane];
    const glm::vec2 from = to_ndc(p, view_.drag_last), to = to_ndc(p, mouse);
    if (glm::distance(mouse, view_.drag_last) > 0.5f) {
        view_.drag_moved = true;
        const float aspect = p.rect.w / p.rect.h;
        if (p.view == PaneView::UV) p.camera2d.pan(from, to, aspect), p.moved_uv = true;
        else if (view_.drag_button == 0) p.camera3d.orbit(from, to);  // a refit keeps the turn
        else p.camera3d.pan(from, to), p.moved3d = true;
        view_.drag_last = mouse;
    }
    if (!ImGui::IsMouseDown(view_.drag_button)) {
        if (!view_.drag_moved && view_.drag_button == 0 && view_.cut_tool)
            if (auto v = vertex_under(p, mouse)) actions.push_back(make_action(Action::Type::PickVertex, *v));
        view_.drag_pane = -1;
    }
}

void App::handle_keys(Actions& actions) {
    const ImGuiIO& io = ImGui::GetIO();
    std::vector<KeyTap> taps;
    taps.swap(key_taps_);  // this frame's, whether or not a text field takes them
    auto tapped = [&](int key, bool with_ctrl) {
        return std::any_of(taps.begin(), taps.end(), [&](const KeyTap& t) { return t.key == key && t.ctrl == with_ctrl; });
    };
    // Esc leaves the Open dialog even from its path field, whose ImGui handling had lost quick taps.
    if (view_.show_open && tapped(GLFW_KEY_ESCAPE, false)) {
        view_.show_open = false;
        return;
    }
    if (io.WantCaptureKeyboard) return;
    // With Ctrl as it was when the key went down (the callback's mods): Ctrl read at the frame
    // had lost a quick Ctrl+Z, and the keys of a path typed after a lost Ctrl+O became shortcuts.
    const bool ctrl_down = io.KeyCtrl;
    auto pressed = [&](int key) { return (ImGui::IsKeyPressed(key, false) && !ctrl_down) || tapped(key, false); };
    auto ctrl_pressed = [&](int key) { return (ImGui::IsKeyPressed(key, false) && ctrl_down) || tapped(key, true); };
    using T = Action::Type;
    // Ctrl+Shift+Z redoes too, as in most editors.
    const bool shift = io.KeyShift || std::any_of(taps.begin(), taps.end(), [](const KeyTap& t) { return t.shift; });
    if (ctrl_pressed(GLFW_KEY_Z)) actions.push_back(make_action(shift ? T::Redo : T::Undo));
    else if (ctrl_pressed(GLFW_KEY_Y)) actions.push_back(make_action(T::Redo));
    else if (ctrl_pressed(GLFW_KEY_O)) view_.show_open = true;
    if (ctrl_down || view_.show_open) return;
    if (pressed(GLFW_KEY_H) || pressed(GLFW_KEY_F1)) view_.show_help = !view_.show_help;
    if (pressed(GLFW_KEY_F)) actions.push_back(make_action(T::FitAll));
    if (pressed(GLFW_KEY_1)) set_pane_count(view_, 1);
    if (pressed(GLFW_KEY_2)) set_pane_count(view_, 2);
    if (pressed(GLFW_KEY_4)) set_pane_count(view_, 4);
    if (pressed(GLFW_KEY_TAB)) view_.active_pane = (view_.active_pane + 1) % view_.pane_count;
    // A pane's keys act on the pane under the mouse, which becomes the active one (its frame
    // shows it): acting on the last-clicked pane had read as the wrong pane reacting.
    const bool pane_key = pressed(GLFW_KEY_LEFT_BRACKET) || pressed(GLFW_KEY_RIGHT_BRACKET) || pressed(GLFW_KEY_V);
    if (const int hovered = pane_at(glm::vec2(io.MousePos.x, io.MousePos.y)); pane_key && hovered >= 0 && !io.WantCaptureMouse)
        view_.active_pane = hovered;
    PaneState& active = view_.panes[view_.active_pane];
    if (pressed(GLFW_KEY_LEFT_BRACKET) || pressed(GLFW_KEY_RIGHT_BRACKET))
        step_pane_stage(active, pressed(GLFW_KEY_RIGHT_BRACKET) ? 1 : -1);
    if (pressed(GLFW_KEY_V)) {
        active.view = active.view == PaneView::UV ? PaneView::Surface3D : PaneView::UV;
        active.fit_uv_pending = true;
    }
    if (pressed(GLFW_KEY_K)) view_.color = ColorMode::Checker;
    if (pressed(GLFW_KEY_Q)) view_.color = ColorMode::QC;
    if (pressed(GLFW_KEY_A)) view_.color = ColorMode::Area;
    if (pressed(GLFW_KEY_G)) view_.color = ColorMode::Angle;
    if (pressed(GLFW_KEY_W)) view_.wireframe = !view_.wireframe;
    if (pressed(GLFW_KEY_L)) view_.flat_shading = !view_.flat_shading;
    if (pressed(GLFW_KEY_M)) view_.mark_faults = !view_.mark_faults;
    if (pressed(GLFW_KEY_C)) view_.cut_tool = !view_.cut_tool;
    if (pressed(GLFW_KEY_N)) actions.push_back(make_action(T::NewPolyline));
    if (pressed(GLFW_KEY_R) && !runner_.busy()) actions.push_back(make_action(T::Run));
    if (pressed(GLFW_KEY_S) && !runner_.busy()) actions.push_back(make_action(T::Step));
    // Esc dismisses a question or a message box first; only without one does it cancel the run.
    if (pressed(GLFW_KEY_ESCAPE) && view_.show_help) view_.show_help = false;
    else if (pressed(GLFW_KEY_ESCAPE) && view_.confirm) view_.confirm.reset();
    else if (pressed(GLFW_KEY_ESCAPE) && !view_.alert.empty()) view_.alert.clear();
    else if (pressed(GLFW_KEY_ESCAPE)) actions.push_back(make_action(T::Cancel));
    if (pressed(GLFW_KEY_F12)) actions.push_back(make_action(T::Screenshot, view_.screenshot_pane, view_.screenshot_path));
}

// The next (+1) or previous (-1) stage that has a map or is asked for: the refined and
// repaired stages when switched off are passed over (a grey "stage skipped" pane).
void App::step_pane_stage(PaneState& pane, int direction) {
    for (int n = 1; n < kNumStages; ++n) {
        const Stage s = Stage(((int(pane.stage) + direction * n) % kNumStages + kNumStages) % kNumStages);
        if (!doc_ || doc_->records[int(s)].state == StageState::Done || doc_->params.runs(s)) {
            pane.stage = s;
            pane.fit_uv_pending = true;
            return;
        }
    }
}

void App::take_screenshots() {
    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    glfwGetWindowSize(window_, &win_w, &win_h);
    const float scale = win_w > 0 ? float(fb_w) / float(win_w) : 1.0f;
    for (const auto& [path, pane] : screenshots_) {
        int x = 0, y = 0, w = fb_w, h = fb_h;
        if (pane >= 0 && pane < view_.pane_count) {
            const Rect& r = view_.panes[pane].rect;
            x = int(r.x * scale);
            w = int(r.w * scale);
            h = int(r.h * scale);
            y = fb_h - int((r.y + r.h) * scale);
        }
        const std::string error = render::save_back_buffer_png(path, x, y, w, h);
        log(error.empty() ? "screenshot " + path : "error: " + error);
        if (!error.empty()) exit_code_ = 2;
    }
    screenshots_.clear();
}

void App::frame(Actions& actions) {
    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    glfwGetWindowSize(window_, &win_w, &win_h);
    const float scale = win_w > 0 ? float(fb_w) / float(win_w) : 1.0f;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();

    const PanelLayout layout = panel_layout(float(win_w), float(win_h));
    layout_panes(layout.panes, view_);
    if (doc_) scene_->sync(*doc_, view_, ranges_);
    if (const bool colorbar = view_.color != ColorMode::Checker; colorbar != colorbar_shown_) {
        colorbar_shown_ = colorbar;  // the fit's margins depend on it (Scene::fit)
        for (PaneState& p : view_.panes) {
            p.fit_uv_pending |= !p.moved_uv;
            p.fit_pending |= !p.moved3d;
        }
    }
    for (int i = 0; i < view_.pane_count; ++i)
        if (view_.panes[i].fit_pending || view_.panes[i].fit_uv_pending) scene_->fit(view_.panes[i], view_.color != ColorMode::Checker);

    view_.widgets.clear();
    const PanelContext ctx{doc_.get(), runner_, ranges_, curves_, *scene_};
    draw_sidebar(ctx, layout.sidebar, view_, actions);
    draw_stats(ctx, layout.stats, view_);
    draw_pane_overlays(ctx, view_, actions);
    draw_alert(layout.panes, view_);
    draw_confirm(layout.panes, view_, actions);
    draw_open_dialog(view_, actions);
    draw_help(view_);
    handle_mouse(actions);
    handle_keys(actions);
    check_preview();
    ImGui::Render();

    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0.09f, 0.09f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (doc_)
        for (int i = 0; i < view_.pane_count; ++i) scene_->draw_pane(view_, view_.panes[i], fb_h, scale);
    glViewport(0, 0, fb_w, fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Waits out the rest of a loop pass that took `seconds`, of which `render_seconds` drawing: 60
// frames a second at most (none in headless runs); while the pipeline runs, drawing takes
// kBusyFrameShare of the time at most, until input comes or the job ends.
void App::pace(double seconds, double render_seconds) {
    using Clock = std::chrono::steady_clock;
    const bool progress_only = runner_.busy() && view_.drag_pane < 0 && timed_frames_ == 0;
    if (!progress_only) {
        const double rest = (options_.headless() ? 0.0 : kFrameSeconds) - seconds;
        if (rest > 0) std::this_thread::sleep_for(std::chrono::duration<double>(rest));
        return;
    }
    const double wait = std::min(render_seconds / kBusyFrameShare, kBusyFrameWait) - seconds;
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
    constexpr double kSlice = 0.01;  // how soon the job's end is seen
    while (Clock::now() < until && !runner_.result_ready()) {
        if (options_.headless()) {
            std::this_thread::sleep_for(std::chrono::duration<double>(kSlice));
            continue;
        }
        const auto t = Clock::now();
        glfwWaitEventsTimeout(kSlice);
        if (Clock::now() - t < std::chrono::duration<double>(0.5 * kSlice)) return;  // an event came
    }
}

// The headless script with its frame: wait for the first run first, settle and take the
// --screenshot last. False when the script cannot be read.
bool App::prepare_script() {
    try {
        if (!options_.script.empty()) script_ = read_script(options_.script);
    } catch (const std::exception& e) {
        std::cerr << "bfree-view: " << e.what() << "\n";
        return false;
    }
    script_.insert(script_.begin(), ScriptCommand{0, {"wait"}});
    script_.push_back({0, {"frames", std::to_string(std::max(options_.frames, 2))}});
    if (options_.print_layout) script_.push_back({0, {"layout"}});  // of the frames just drawn
    if (!options_.screenshot.empty()) script_.push_back({0, {"screenshot", options_.screenshot}});
    return true;
}

// One pass of the loop: events, results, the script's commands, the frame and its actions.
// Returns the pass's seconds and, of those, the drawing's.
std::pair<double, double> App::loop_pass() {
    const auto t0 = std::chrono::steady_clock::now();
    if (options_.headless() || runner_.busy() || view_.drag_pane >= 0) glfwPollEvents();
    else glfwWaitEventsTimeout(0.1);
    hold_quick_taps();
    poll_runner();
    for (const std::string& path : dropped_) open_file(make_action(Action::Type::OpenMesh, -1, path));
    dropped_.clear();
    refresh_statistics();
    Actions actions;
    if (options_.headless()) script_step(actions);
    if (timed_frames_ > 0 && spin_pane_ != kSpinNone)
        for (int i = 0; i < view_.pane_count; ++i)
            if (spin_pane_ == kSpinAll || spin_pane_ == i) view_.panes[i].camera3d.rotate(2.0f, 0.0f);
    const auto drawn = std::chrono::steady_clock::now();
    frame(actions);
    take_screenshots();
    if (timed_frames_ > 0) glFinish();
    glfwSwapBuffers(window_);
    const double render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - drawn).count();
    for (const Action& a : actions) apply(a);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), render_seconds};
}

int App::run() {
    if (!create_window()) return 2;
    init_imgui();
    try {
        scene_ = std::make_unique<Scene>();
        scene_->init();
    } catch (const std::exception& e) {
        std::cerr << "bfree-view: " << e.what() << "\n";
        return 2;
    }
    if (options_.headless() && !prepare_script()) return 1;
    load_initial();
    const auto start = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window_)) {
        const auto [seconds, render_seconds] = loop_pass();
        if (timed_frames_ > 0) {
            timed_ms_ += seconds * 1000.0;
            ++timed_count_;
            if (--timed_frames_ == 0) spin_pane_ = kSpinNone;
        }
        if (options_.headless()) {
            if (!script_running() && timed_frames_ == 0 && settle_frames_ == 0) break;
            if (std::chrono::steady_clock::now() - start > std::chrono::seconds(options_.timeout_s)) {
                log("error: headless run timed out after " + std::to_string(options_.timeout_s) + " s");
                exit_code_ = 3;
                break;
            }
        }
        pace(seconds, render_seconds);
    }
    if (options_.timing && timed_count_ > 0)
        std::cout << "frame_ms " << timed_ms_ / timed_count_ << " over " << timed_count_ << " frames\n";
    return exit_code_;
}

}  // namespace bfree::viewer
