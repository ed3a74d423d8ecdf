#pragma once
// The ImGui panels. They read the document, edit ViewState and emit Actions; nothing here
// changes the document directly. Defined in sidebar.cpp, stats_panel.cpp, pane_overlays.cpp and
// panels.cpp (layout, dialogs); widgets.h holds what they share.
#include "app/viewer/actions.h"
#include "app/viewer/document.h"
#include "app/viewer/heatmap.h"
#include "app/viewer/pipeline_runner.h"
#include "app/viewer/scene.h"
#include "app/viewer/view_state.h"

namespace bfree::viewer {

struct PanelContext {
    const Document* doc;  // null when nothing is loaded
    const PipelineRunner& runner;
    const HeatmapRanges& ranges;
    const FaceSequenceCurves& curves;
    const Scene& scene;
};

struct PanelLayout {
    Rect sidebar, stats, panes;  // window pixels
};

// Sidebar left, statistics strip along the bottom, panes in the rest.
PanelLayout panel_layout(float width, float height);
// Sets view.panes[i].rect for the visible panes (1, 2 side by side, or 2 by 2).
void layout_panes(const Rect& area, ViewState& view);

void draw_sidebar(const PanelContext& ctx, const Rect& rect, ViewState& view, Actions& actions);
void draw_stats(const PanelContext& ctx, const Rect& rect, ViewState& view);
void draw_pane_overlays(const PanelContext& ctx, ViewState& view, Actions& actions);
// The last error or warning (ViewState::alert) over the top of the panes, with an OK button.
void draw_alert(const Rect& panes, ViewState& view);
// ViewState::confirm's question with Replace and Cancel; Replace emits the waiting action.
void draw_confirm(const Rect& panes, ViewState& view, Actions& actions);
void draw_help(ViewState& view);
void draw_open_dialog(ViewState& view, Actions& actions);

}  // namespace bfree::viewer
