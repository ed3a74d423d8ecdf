#include "app/viewer/widgets.h"

#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>

namespace bfree::viewer {
namespace {

constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;

}  // namespace

std::string range_text(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, std::abs(v) >= 1e3f && std::abs(v) < 1e5f ? "%.0f" : "%.3g", v);
    return buf;
}

ImU32 to_u32(const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); }

glm::vec3 stage_color(int k) {
    static constexpr glm::vec3 kColors[kNumStages] = {glm::vec3(0.95, 0.55, 0.2), glm::vec3(0.45, 0.65, 1.0),
                                                      glm::vec3(0.5, 0.9, 0.4),   glm::vec3(0.3, 0.9, 0.85),
                                                      glm::vec3(0.75, 0.6, 1.0),  glm::vec3(1.0, 0.9, 0.35)};
    return kColors[k];
}

void begin_fixed(const char* name, const Rect& r) {
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
    ImGui::Begin(name, nullptr, kFixedWindow);
}

void remember_widget(ViewState& view, const char* name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    view.widgets.push_back({name, Rect{a.x, a.y, b.x - a.x, b.y - a.y}});
}

void button_action(const char* label, Actions& actions, Action::Type type, bool enabled) {
    if (!enabled) ImGui::BeginDisabled();
    if (ImGui::Button(label)) actions.push_back(make_action(type));
    if (!enabled) ImGui::EndDisabled();
}

void path_field(const char* label, std::string& path) {
    ImGui::InputText(label, &path);
    if (ImGui::IsItemHovered() && !ImGui::IsItemActive() && !path.empty()) ImGui::SetTooltip("%s", path.c_str());
}

}  // namespace bfree::viewer
