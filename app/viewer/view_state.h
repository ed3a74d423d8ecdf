#pragma once
// Everything the UI shows and remembers between frames. No UI state lives in `static` locals:
// widgets edit this struct (pure view settings) or emit Actions (anything with side effects).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/io/folder_listing.h"
#include "app/render/camera.h"
#include "app/viewer/actions.h"
#include "core/pipeline/pipeline.h"

namespace bfree::viewer {

enum class PaneView { Surface3D = 0, UV = 1 };
enum class ColorMode { Checker = 0, QC = 1, Area = 2, Angle = 3 };

struct Rect {
    float x = 0, y = 0, w = 0, h = 0;  // window pixels, origin top-left
    bool contains(const glm::vec2& p) const { return p.x >= x && p.y >= y && p.x < x + w && p.y < y + h; }
};

// A pane this low gets the one-line colorbar (pane_overlays.cpp), and its fit leaves room for
// that only: in a 960x600 window the full one and the header had left the mesh 66 of 200 pixels.
inline bool compact_pane(const Rect& pane) { return pane.h < 260.0f; }

struct PaneState {
    Stage stage = Stage::Circle;
    PaneView view = PaneView::Surface3D;
    render::Camera3D camera3d;
    render::Camera2D camera2d;
    bool fit_pending = true;     // fit both cameras when the stage is ready (new mesh, key F)
    bool face_pending = true;    // and turn the 3D one to the mesh's broad side (new mesh only)
    bool fit_uv_pending = true;  // fit the UV camera (new results, new stage)
    // Zoomed or panned by the user since the last fit: such a camera is not refitted when the
    // colorbar comes or goes (a fit without it had left the colorbar over the layout's bottom).
    bool moved3d = false, moved_uv = false;
    Rect rect;                // where it was drawn this frame
    float header_bottom = 0;  // of its header box, pixels below the pane's top (last frame): the fit stays under it
};

struct ValueRange {
    float lo = 0, hi = 1;
    bool log = false;  // colours placed by log(v): QC's log scale, lo > 0
};

struct ViewState {
    int pane_count = 4;
    std::array<PaneState, 4> panes;
    int active_pane = 0;  // the pane the histogram and shortcuts act on

    ColorMode color = ColorMode::Checker;
    int checker_style = 0;       // 0 checker, 1 grid
    float checker_cells = 24.0f;  // cells across the UV layout's larger side
    bool wireframe = false;
    bool flat_shading = false;
    bool show_seams = true;
    int plot_request = -1;        // a statistics tab to bring forward once (script `plot`): 0 histogram, 1 area, 2 angle
    bool mark_faults = true;      // outline (UV) and dot (specks) on flipped, degenerate, crossing faces
    std::string hovered_fault;    // the fault under the mouse in a UV pane, as its tooltip says
    bool show_export = false;     // open the sidebar's Export section and scroll to it (next frame)
    bool lock_range = true;       // one colormap range for every pane
    // QC on a log scale from 1 to each stage's max: a p95 range paints every outlier its top
    // colour alike (a circle map's QC of 30 and of 7,000 look the same).
    bool qc_log = false;
    bool manual_range = false;
    ValueRange manual;            // when manual_range

    bool cut_tool = false;        // clicks on the surface pick cut vertices
    bool auto_run = true;         // re-run the pipeline after a cut or option edit
    int auto_cut_landmarks = 0;  // 0: chosen from the shape
    bool auto_cut_holes = false;  // Auto cut joins every hole to the outer loop too
    int hovered_vertex = -1;
    std::vector<int> preview_path;  // last pick -> hovered vertex
    // Topology the cut would have with the preview committed, checked once the mouse rests
    // (a check costs ~60 ms at 75K faces, too much for every mouse move).
    int preview_rest_frames = 0;
    bool preview_checked = false;
    bool preview_is_disk = false;
    std::string preview_message;

    bool show_help = false;
    bool show_open = false;
    std::string open_path;
    FolderListing open_listing;  // of browsed_folder(open_path), listed again when that changes
    int open_cursor_end = 0;       // frames left in which the path field takes the keys, cursor at its end
    bool open_picked = false;      // the path is a file clicked in the listing: the listing is not filtered by it
    double open_click_time = -1;   // of that click (ImGui's clock): a second one on it soon opens it
    std::string open_missing;      // a path Open found missing, said until the path changes
    std::vector<std::string> recent;
    std::string cut_path = "cut.txt";
    std::string screenshot_path = "bfree-view.png";
    int screenshot_pane = -1;  // -1: whole window
    std::string export_path = "bfree-export.glb";
    int export_stage = -1;       // Stage index; -1: the final stage (final_stage)
    int export_heatmap = 0;      // 0 none, 1 QC, 2 area (baked as vertex colours)
    bool export_all_uv = false;  // glTF: one UV set per stage

    std::vector<std::string> messages;  // newest last; errors start with "error: "
    int messages_logged = 0;  // all the session's messages, also those dropped from the list
    int messages_shown = 0;   // of them, those the Messages box has scrolled to
    std::string alert;  // the last error or warning, shown over the panes until dismissed
    // A save or export that would replace files, waiting for the user's Replace or Cancel.
    std::optional<Action> confirm;
    std::string confirm_question;
    std::string confirm_yes = "Replace";  // its button ("Discard" for a cut not saved)
    int alerts_unseen = 0;  // errors and warnings shown there before it and not dismissed
    // Widget rectangles by name ("run", "step"), printed by the script command `layout`.
    std::vector<std::pair<std::string, Rect>> widgets;

    // Mouse drag on a pane.
    int drag_pane = -1, drag_button = -1;
    glm::vec2 drag_last = glm::vec2(0);
    bool drag_moved = false;
};

// 1, 2 or 4 panes; the pane shapes change, so every camera refits.
inline void set_pane_count(ViewState& view, int count) {
    if (count == view.pane_count) return;
    view.pane_count = count;
    if (view.active_pane >= count) view.active_pane = 0;
    for (auto& p : view.panes) p.fit_pending = p.fit_uv_pending = true;
}

}  // namespace bfree::viewer
