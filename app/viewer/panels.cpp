#include "app/viewer/panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/viewer/widgets.h"

namespace bfree::viewer {
namespace {

constexpr float kSidebarWidth = 330.0f;
constexpr float kStatsHeight = 196.0f;

}  // namespace

PanelLayout panel_layout(float width, float height) {
    PanelLayout l;
    l.sidebar = {0, 0, kSidebarWidth, height};
    l.stats = {kSidebarWidth, height - kStatsHeight, width - kSidebarWidth, kStatsHeight};
    l.panes = {kSidebarWidth, 0, width - kSidebarWidth, height - kStatsHeight};
    return l;
}

void layout_panes(const Rect& a, ViewState& view) {
    const float gap = 2;
    for (int i = 0; i < view.pane_count; ++i) {
        Rect& r = view.panes[i].rect;
        if (view.pane_count == 1) r = a;
        else if (view.pane_count == 2) r = {a.x + i * (a.w + gap) / 2, a.y, (a.w - gap) / 2, a.h};
        else r = {a.x + (i % 2) * (a.w + gap) / 2, a.y + (i / 2) * (a.h + gap) / 2, (a.w - gap) / 2, (a.h - gap) / 2};
    }
}

void draw_help(ViewState& view) {
    if (!view.show_help) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(1.0f);  // the stage rows behind had shown through its text
    ImGui::Begin("Shortcuts", &view.show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    const char* rows[][2] = {
        {"left drag", "orbit (3D) / pan (UV)"}, {"right or middle drag", "pan"}, {"wheel", "zoom"},
        {"F", "fit all panes"}, {"1 / 2 / 4", "number of panes"}, {"Tab", "next pane (histogram, stage keys)"},
        {"[ / ]", "previous / next stage in the active pane"}, {"V", "3D / UV in the active pane"},
        {"K Q A G", "colour: checker, QC, area, angle"}, {"W / L", "wireframe / flat shading"},
        {"M", "mark faults (outlines, dots) on/off"},
        {"C", "cut tool on/off"}, {"click (cut tool)", "pick a vertex, path follows the mouse"},
        {"N", "start a new polyline"}, {"Ctrl+Z / Ctrl+Y (Ctrl+Shift+Z)", "undo / redo cut"}, {"R / S", "run / step pipeline"},
        {"Esc", "dismiss the message, else cancel the run"}, {"Ctrl+O", "open a mesh or cut file"}, {"F12", "screenshot"},
        {"H or F1", "this help"}, {"drop a file", "open a mesh, or load a cut onto the mesh"}};
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const auto& r : rows) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextColored(ImVec4(1, 0.85f, 0.4f, 1), "%s", r[0]);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(r[1]);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

void draw_open_dialog(ViewState& view, Actions& actions) {
    if (!view.show_open) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
    ImGui::Begin("Open", &view.show_open, ImGuiWindowFlags_NoSavedSettings);
    ImGui::PushTextWrapPos(0.0f);  // the window's width: at 520 pixels the line ran past it
    ImGui::TextDisabled("mesh (.obj .off .ply .stl .glb .gltf) or cut file (.cut .paths .selection.txt); Esc closes");
    ImGui::PopTextWrapPos();
    ImGui::SetNextItemWidth(-70);
    // Typing goes to the path at once (Ctrl+O then a path): else the keys act as shortcuts.
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter =
        ImGui::InputText("##path", &view.open_path, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && !view.open_path.empty()) {
        actions.push_back(make_action(Action::Type::OpenMesh, -1, view.open_path));
        view.show_open = false;
    }
    if (!view.recent.empty()) ImGui::TextUnformatted("recent");
    for (const std::string& r : view.recent)
        if (ImGui::Selectable(r.c_str())) view.open_path = r;
    ImGui::End();
}

}  // namespace bfree::viewer
