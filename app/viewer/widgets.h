#pragma once
// What the panels (sidebar.cpp, stats_panel.cpp, pane_overlays.cpp, panels.cpp) share: colours,
// the stages' and colour modes' names, small ImGui helpers. Internal to app/viewer.
#include <string>

#include <glm/glm.hpp>
#include <imgui.h>

#include "app/viewer/actions.h"
#include "app/viewer/heatmap.h"
#include "app/viewer/view_state.h"

namespace bfree::viewer {

inline const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
inline const ImVec4 kOkColor(0.45f, 0.9f, 0.45f, 1.0f);
inline const ImVec4 kWarningColor(1.0f, 0.75f, 0.3f, 1.0f);
inline const ImVec4 kFaultColor(1.0f, 0.3f, 1.0f, 1.0f);  // fault counts: the flip magenta, lightened for text
inline const char* const kStageNames[kNumStages] = {"circle", "free-conformal", "free-qh", "fixed-qh", "refined", "repaired"};
inline const char* const kColorNames[kNumColorModes] = {"checkerboard  (K)", "conformal QC  (Q)", "area, log  (A)", "angle error  (G)"};  // with their keys

ImU32 to_u32(const glm::vec3& c);

// A colour range's end as the colorbars and the histogram write it: 3 significant digits, but
// whole numbers from 1,000 to 99,999 ("3914", where %.3g wrote "3.91e+03").
std::string range_text(float v);

// Stage colours of the Fig. 6 curves and the table's first column.
// No stage in pink or magenta: that colour means a fault (flip counts stand beside the names).
glm::vec3 stage_color(int k);

// A window at r that the user cannot move, resize or collapse (the sidebar, the statistics).
void begin_fixed(const char* name, const Rect& r);

// Records the last item's rectangle, so tests can click it with xdotool.
void remember_widget(ViewState& view, const char* name);

// A button that emits `type`, greyed out unless `enabled`.
void button_action(const char* label, Actions& actions, Action::Type type, bool enabled = true);

// A file path field whose whole text shows on hover (a long one is cut off in the sidebar).
void path_field(const char* label, std::string& path);

}  // namespace bfree::viewer
