#include "app/viewer/panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "app/io/folder_listing.h"
#include "core/cut/cut_io.h"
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

namespace {

// A file in the listing: a click picks it, a second click on it within half a second opens it
// (ImGui's own double click, 0.3 s and read once a frame, missed quick clicks at 150 ms a frame).
// Cut files apart from meshes, in the sidebar's grey.
void file_entry(const std::string& name, const std::string& path, ViewState& view, Actions& actions) {
    const bool cut = is_cut_file_name(name);
    if (cut) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    const bool clicked = ImGui::Selectable(name.c_str(), view.open_path == path);
    if (cut) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(name.c_str()).x > ImGui::GetContentRegionAvail().x)
        ImGui::SetTooltip("%s", name.c_str());  // a long name is cut off
    if (!clicked) return;
    const double now = ImGui::GetTime();
    const bool twice = view.open_path == path && now - view.open_click_time < 0.5;
    view.open_path = path;
    view.open_picked = true;
    view.open_click_time = now;
    view.open_cursor_end = 2;  // Return opens it
    if (twice) {
        actions.push_back(make_action(Action::Type::OpenMesh, -1, path));
        view.show_open = false;
    }
}

// The folder the typed path is in: its subfolders (a click goes in) and the meshes and cut
// files there (file_entry).
void folder_browser(ViewState& view, Actions& actions) {
    const std::string folder = browsed_folder(view.open_path);
    if (ImGui::IsWindowAppearing() || view.open_listing.folder != folder) view.open_listing = list_folder(folder);
    const FolderListing& l = view.open_listing;
    // A file clicked filters nothing (the others stay in view); one typed or completed does.
    const std::string filter = view.open_picked ? "" : typed_name(view.open_path);
    if (filter.empty()) ImGui::TextDisabled("in %s (Tab completes)", l.folder.c_str());
    else ImGui::TextDisabled("in %s, starting '%s' (Tab completes)", l.folder.c_str(), filter.c_str());
    // About 14 rows at 800 pixels high, more in a taller window (it had stayed at 14 at 1080).
    const float height = ImGui::GetIO().DisplaySize.y * 0.35f;
    ImGui::BeginChild("##folder", ImVec2(0, height), true);
    const std::string base = l.folder == "/" ? "/" : l.folder + "/";
    std::string go;  // a folder clicked: listed next frame
    // A double click's second click lands in the new listing: not a click of its own (a double
    // click on ../ had gone up twice).
    const bool second_click = ImGui::IsMouseDoubleClicked(0);
    if (l.folder != "/" && ImGui::Selectable("../") && !second_click) go = std::filesystem::path(l.folder).parent_path().string() + "/";
    int shown = 0;
    for (const FolderEntry& e : l.entries) {
        if (!name_matches(e, filter)) continue;
        ++shown;
        const std::string path = base + e.name;
        if (e.folder) {
            if (ImGui::Selectable((e.name + "/").c_str()) && !second_click) go = path + "/";
            continue;
        }
        file_entry(e.name, path, view, actions);
    }
    if (!l.error.empty()) ImGui::TextColored(kErrorColor, "%s", l.error.c_str());
    else if (l.entries.empty()) ImGui::TextDisabled("no folders, meshes or cut files here");
    else if (shown == 0) ImGui::TextDisabled("none of its %zu entries starts '%s'", l.entries.size(), filter.c_str());
    if (l.truncated) ImGui::TextDisabled("(the first %zu entries only)", l.entries.size());
    if (l.others > 0) ImGui::TextDisabled("%d other %s not shown", l.others, l.others == 1 ? "file" : "files");
    ImGui::EndChild();
    if (!go.empty()) {
        view.open_path = go;
        view.open_picked = false;
        view.open_cursor_end = 2;
    }
}

struct PathFieldState {
    const FolderListing* listing;
    bool to_end;
};

// The path field's callback. Tab completes the typed name from the listing, as a shell does.
// After a folder was entered, the cursor goes to the end, so that typing goes on after it
// (selected all, the first key had replaced the folder's path).
int path_field_callback(ImGuiInputTextCallbackData* data) {
    const PathFieldState& state = *static_cast<const PathFieldState*>(data->UserData);
    if (data->EventFlag == ImGuiInputTextFlags_CallbackCompletion) {
        const std::string text(data->Buf, size_t(data->BufTextLen));
        const size_t slash = text.find_last_of('/');
        const size_t start = slash == std::string::npos ? 0 : slash + 1;
        const std::string name = text.substr(start);
        if (browsed_folder(text) != state.listing->folder) return 0;  // listed next frame
        const std::string done = completed_name(*state.listing, name);
        if (done == name) return 0;
        data->DeleteChars(int(start), int(name.size()));
        data->InsertChars(int(start), done.c_str());
        return 0;
    }
    if (state.to_end) data->CursorPos = data->SelectionStart = data->SelectionEnd = data->BufTextLen;
    return 0;
}

}  // namespace

void draw_open_dialog(ViewState& view, Actions& actions) {
    if (!view.show_open) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
    ImGui::SetNextWindowBgAlpha(1.0f);  // the panes' text had shown through the listing
    ImGui::Begin("Open", &view.show_open, ImGuiWindowFlags_NoSavedSettings);
    ImGui::PushTextWrapPos(0.0f);  // the window's width: at 520 pixels the line ran past it
    ImGui::TextDisabled("mesh (.obj .off .ply .stl .glb .gltf) or cut file (.cut .paths .selection.txt); Esc closes");
    ImGui::PopTextWrapPos();
    ImGui::SetNextItemWidth(-70);
    // Typing goes to the path at once (Ctrl+O then a path): else the keys act as shortcuts.
    // Focused on the first frame, the field is active (and its cursor can move) on the second.
    const bool to_end = view.open_cursor_end > 0;
    if (ImGui::IsWindowAppearing() || view.open_cursor_end == 2) ImGui::SetKeyboardFocusHere();
    if (to_end) --view.open_cursor_end;
    const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackCompletion |
                                      (to_end ? ImGuiInputTextFlags_CallbackAlways : ImGuiInputTextFlags_AutoSelectAll);
    PathFieldState state{&view.open_listing, to_end};
    const bool enter = ImGui::InputText("##path", &view.open_path, flags, path_field_callback, &state);
    if (ImGui::IsItemEdited()) view.open_picked = false, view.open_missing.clear();
    ImGui::SameLine();
    std::error_code ec;
    const bool is_folder = std::filesystem::is_directory(view.open_path, ec);
    if ((ImGui::Button("Open") || enter) && !view.open_path.empty()) {
        if (is_folder) {  // Return on a folder goes into it, as in a file manager
            if (view.open_path.back() != '/') view.open_path += '/';
            view.open_cursor_end = 2;
        } else if (!std::filesystem::exists(view.open_path, ec)) {  // said here, the dialog open to mend it
            view.open_missing = view.open_path;
            view.open_cursor_end = 2;
        } else {
            actions.push_back(make_action(Action::Type::OpenMesh, -1, view.open_path));
            view.show_open = false;
        }
    }
    if (!view.open_missing.empty() && view.open_missing == view.open_path)
        ImGui::TextColored(kErrorColor, "no such file or folder: %s", view.open_missing.c_str());
    folder_browser(view, actions);
    if (!view.recent.empty()) ImGui::TextUnformatted("recent");
    for (const std::string& r : view.recent)
        if (ImGui::Selectable(r.c_str())) view.open_path = r, view.open_picked = true;
    ImGui::End();
}

}  // namespace bfree::viewer
