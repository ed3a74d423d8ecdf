// Over each pane: its stage, view and numbers, the colorbar, the fault summary; the message box.
#include "app/viewer/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/viewer/widgets.h"

namespace bfree::viewer {
namespace {

// Where the panes share a range set by another stage, this stage's own top (its p95, or its max
// on QC's log scale) is marked on the bar: on pig, circle's 2.87 against fixed-qh's 33.1 had read
// as "QC near 1 everywhere". `taken`: the label spans on the bar's bottom line, the ends' first.
void own_range_tick(const ViewState& view, const ValueRange& r, const ValueRange& own, ImVec2 p, float w, float h,
                    std::vector<std::pair<float, float>>& taken) {
    if (!view.lock_range || view.manual_range || !(own.hi > own.lo)) return;
    const float t = colorbar_position(own.hi, r);
    if (t > 0.9f) return;
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImU32 white = IM_COL32(255, 255, 255, 255);
    // White on a dark edge: on log area's white middle a white line alone was invisible.
    auto tick = [&](float x) {
        dl->AddLine(ImVec2(x, p.y - 3), ImVec2(x, p.y + h + 3), IM_COL32(0, 0, 0, 230), 4.0f);
        dl->AddLine(ImVec2(x, p.y - 2), ImVec2(x, p.y + h + 2), white, 2.0f);
    };
    const float x = p.x + w * t;
    tick(x);
    if (view.color == ColorMode::Area) tick(p.x + w * colorbar_position(own.lo, r));
    const float zero = ImGui::CalcTextSize("0").x;
    // Clear of the ends' numbers, taken[0] and [1] (and of log area's 0 in the middle); the
    // shortest wording that fits (log area's half bar has no room for the whole one).
    const float left = (view.color == ColorMode::Area ? p.x + 0.5f * (w + zero) : taken[0].second) + 6;
    const std::string value = range_text(own.hi);
    for (const std::string& text : {std::string(r.log ? "max" : "p95") + " here " + value, "here " + value, value}) {
        const float tw = ImGui::CalcTextSize(text.c_str()).x, right = taken[1].first - 6 - tw;
        if (right < left) continue;
        const float at = std::clamp(x - 0.5f * tw, left, right);
        dl->AddText(ImVec2(at, p.y + h + 2), white, text.c_str());
        taken.emplace_back(at, at + tw);
        return;
    }
}

// A log range's powers of ten, ticked under the bar and labelled where the label is clear of
// the others (`taken`).
void decade_labels(const ValueRange& r, ImVec2 p, float w, float h, std::vector<std::pair<float, float>>& taken) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    for (float v : decade_ticks(r)) {
        const float x = p.x + w * colorbar_position(v, r);
        dl->AddLine(ImVec2(x, p.y + h - 4), ImVec2(x, p.y + h + 1), text, 1.0f);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", v);
        const float tw = ImGui::CalcTextSize(buf).x, x0 = x - 0.5f * tw, x1 = x + 0.5f * tw;
        const bool clear = std::none_of(taken.begin(), taken.end(),
                                        [&](const auto& s) { return x0 < s.second + 6 && s.first < x1 + 6; });
        if (!clear) continue;
        dl->AddText(ImVec2(x0, p.y + h + 2), text, buf);
        taken.emplace_back(x0, x1);
    }
}

// The bar's colours, with pointed ends where values beyond the range take the end colour
// (matplotlib's "extend"): the top of every quantity, and the bottom of log area; QC's 1 and
// angle error's 0 are true minima.
void colorbar_strip(ImDrawList* dl, ColorMode mode, ImVec2 p, float w, float h) {
    const render::Colormap map = colormap_of(mode);
    constexpr int kSteps = 64;
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = p.x + w * i / kSteps, x1 = p.x + w * (i + 1) / kSteps;
        dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 1, p.y + h), to_u32(render::colormap(map, (i + 0.5f) / kSteps)));
    }
    dl->AddTriangleFilled(ImVec2(p.x + w, p.y), ImVec2(p.x + w + 9, p.y + 0.5f * h), ImVec2(p.x + w, p.y + h),
                          to_u32(render::colormap(map, 1.0f)));
    if (mode == ColorMode::Area)
        dl->AddTriangleFilled(ImVec2(p.x, p.y), ImVec2(p.x, p.y + h), ImVec2(p.x - 9, p.y + 0.5f * h),
                              to_u32(render::colormap(map, 0.0f)));
}

// A low pane's colorbar: one line, "lo [bar] hi", with the own-range tick but no words (the
// sidebar names the quantity, the header counts the flips).
void compact_colorbar(const ViewState& view, const ValueRange& r, const ValueRange& own, const Rect& pane) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%s", range_text(r.lo).c_str());
    std::snprintf(hi, sizeof hi, r.log ? "%s log" : "%s", range_text(r.hi).c_str());
    const float font = ImGui::GetFontSize(), lw = ImGui::CalcTextSize(lo).x, hw = ImGui::CalcTextSize(hi).x;
    const float w = std::min(200.0f, 0.45f * pane.w), h = 10;
    const ImVec2 p(pane.x + pane.w - w - hw - 24, pane.y + pane.h - font - 8);
    dl->AddRectFilled(ImVec2(p.x - lw - 20, p.y - 3), ImVec2(p.x + w + hw + 18, p.y + font + 3), IM_COL32(20, 20, 24, 200), 4.0f);
    const ImVec2 bar(p.x, p.y + 0.5f * (font - h));
    colorbar_strip(dl, view.color, bar, w, h);
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    dl->AddText(ImVec2(p.x - lw - 12, p.y), text, lo);
    dl->AddText(ImVec2(p.x + w + 13, p.y), text, hi);
    if (!view.lock_range || view.manual_range || !(own.hi > own.lo)) return;
    const float t = colorbar_position(own.hi, r);
    if (t <= 0.9f) dl->AddLine(ImVec2(p.x + w * t, bar.y - 2), ImVec2(p.x + w * t, bar.y + h + 2), IM_COL32(255, 255, 255, 255), 2.0f);
}

void colorbar(const ViewState& view, const ValueRange& r, const ValueRange& own, const Rect& pane) {
    if (compact_pane(pane)) return compact_colorbar(view, r, own, pane);
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const float w = std::min(260.0f, 0.6f * pane.w), h = 14;  // at most 60% of a small pane
    const ImVec2 p(pane.x + pane.w - w - 16, pane.y + pane.h - h - 30);
    const std::string name = quantity_label(view.color, r);
    const char* label = name.c_str();
    const char* flip = "flipped";
    const ImVec2 fs = ImGui::CalcTextSize(flip);
    // The quantity's name goes a line higher where it would run into the flip legend (a small
    // pane's "angle error (deg)").
    const bool stacked = ImGui::CalcTextSize(label).x + fs.x + 24 > w;
    const float label_y = p.y - ImGui::GetFontSize() - 3 - (stacked ? fs.y + 2 : 0.0f);
    dl->AddRectFilled(ImVec2(p.x - 14, label_y - 5), ImVec2(p.x + w + 14, p.y + h + ImGui::GetFontSize() + 6),
                      IM_COL32(20, 20, 24, 200), 4.0f);
    colorbar_strip(dl, view.color, p, w, h);
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    dl->AddText(ImVec2(p.x, label_y), text, label);
    char buf[32];
    std::vector<std::pair<float, float>> taken;  // the labels' spans on the line under the bar
    std::snprintf(buf, sizeof buf, "%s", range_text(r.lo).c_str());
    dl->AddText(ImVec2(p.x, p.y + h + 2), text, buf);
    taken.emplace_back(p.x, p.x + ImGui::CalcTextSize(buf).x);
    std::snprintf(buf, sizeof buf, "%s", range_text(r.hi).c_str());
    const float hi_x = p.x + w - ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(hi_x, p.y + h + 2), text, buf);
    taken.emplace_back(hi_x, p.x + w);
    if (view.color == ColorMode::Area) {
        dl->AddText(ImVec2(p.x + w * 0.5f - ImGui::CalcTextSize("0").x * 0.5f, p.y + h + 2), text, "0");
    }
    own_range_tick(view, r, own, p, w, h, taken);
    decade_labels(r, p, w, h, taken);
    // Legend of the flip colour, right-aligned above the bar.
    const float fx = p.x + w - fs.x;
    dl->AddRectFilled(ImVec2(fx - 14, p.y - fs.y + 1), ImVec2(fx - 4, p.y - 7), to_u32(render::kFlipColor));
    dl->AddText(ImVec2(fx, p.y - fs.y - 3), text, flip);
}

// "label: 3, 17, 42, ... (N)": the first items of a fault list, as the report has them.
std::string id_list(const char* label, const std::vector<std::string>& items) {
    std::string text = std::string(label) + ":";
    constexpr size_t kShown = 12;
    for (size_t i = 0; i < std::min(items.size(), kShown); ++i) text += (i ? ", " : " ") + items[i];
    if (items.size() > kShown) text += ", ... (" + std::to_string(items.size()) + ")";
    return text;
}

std::vector<std::string> ids(const std::vector<int>& faces) {
    std::vector<std::string> out;
    for (int f : faces) out.push_back(std::to_string(f));
    return out;
}

// A pane's faults: flips always, degenerate faces and boundary crossings where there are any,
// in the flip colour, with their face ids on hover; "valid" where there is nothing to repair.
// `room`: the width left on the line; the summary goes on a line of its own where it does not fit
// (a 1024-pixel window's 4 panes, where it ran under the next pane's header).
void fault_summary(const DistortionSummary& m, const StageDiagnostics& d, float room) {
    const bool valid = m.flipped + m.degenerate + m.boundary_self_intersections == 0;
    std::string text = valid ? "flips 0, valid" : "flips " + std::to_string(m.flipped);
    if (m.degenerate > 0) text += "  degenerate " + std::to_string(m.degenerate);
    if (m.boundary_self_intersections > 0) text += "  crossings " + std::to_string(m.boundary_self_intersections);
    if (ImGui::CalcTextSize(text.c_str()).x + ImGui::GetStyle().ItemSpacing.x <= room) ImGui::SameLine();
    ImGui::TextColored(valid ? kOkColor : kFaultColor, "%s", text.c_str());
    if (valid || !ImGui::IsItemHovered()) return;
    std::string lists;
    if (!d.flipped_faces.empty()) lists += id_list("flipped faces", ids(d.flipped_faces)) + "\n";
    if (!d.degenerate_faces.empty()) lists += id_list("degenerate faces", ids(d.degenerate_faces)) + "\n";
    if (!d.boundary_crossings.empty()) {
        std::vector<std::string> pairs;
        for (const auto& [a, b] : d.boundary_crossings) pairs.push_back(std::to_string(a) + "/" + std::to_string(b));
        lists += id_list("crossing boundary edges, by their faces", pairs) + "\n";
    }
    ImGui::SetTooltip("%s(face ids of the cut mesh, as in the CLI's --report and --faces-csv)", lists.c_str());
}

// The ways to cut a mesh that is no disk, in the active pane's header: the sidebar's Cut section
// can be below the fold.
void cut_buttons(ViewState& view, Actions& actions) {
    if (ImGui::Button("Auto cut##pane"))
        actions.push_back(auto_cut_action(view.auto_cut_landmarks, view.auto_cut_holes));
    ImGui::SameLine();
    ImGui::Checkbox("cut tool (C): click vertices##pane", &view.cut_tool);
}

// What the cut would be with the hovered path added, in the pane under the mouse: the sidebar's
// line is below the fold at 1280x800, and the mouse is on the mesh while the user aims.
void preview_line(const ViewState& view, const Rect& pane) {
    const ImVec2 m = ImGui::GetMousePos();
    if (view.preview_path.empty() || !view.preview_checked || m.x < pane.x || m.x >= pane.x + pane.w || m.y < pane.y ||
        m.y >= pane.y + pane.h)
        return;
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + pane.w - 40);
    ImGui::TextColored(view.preview_is_disk ? kOkColor : kErrorColor, "with the hovered path: %s", view.preview_message.c_str());
    ImGui::PopTextWrapPos();
}

// The pane's stage (a combo; "file map" for a file's own UVs) and its 3D / UV switch.
void stage_and_view_controls(PaneState& pane, bool file_map) {
    int stage = int(pane.stage);
    if (file_map) {  // one map, no stages to choose from until a run
        ImGui::AlignTextToFramePadding();
        ImGui::Text("file map");
    } else {
        ImGui::SetNextItemWidth(140);
        if (ImGui::Combo("##stage", &stage, kStageNames, kNumStages)) {
            pane.stage = Stage(stage);
            pane.fit_uv_pending = true;
        }
    }
    ImGui::SameLine();
    int v = int(pane.view);
    ImGui::RadioButton("3D", &v, 0);
    ImGui::SameLine();
    ImGui::RadioButton("UV", &v, 1);
    if (v != int(pane.view)) {
        pane.view = PaneView(v);
        pane.fit_uv_pending = true;
    }
}

// A computed map's lines: its means, its faults, where a repair came from, whether it is outdated.
void map_summary(const PanelContext& ctx, const PaneState& pane) {
    const Document& doc = *ctx.doc;
    const Stage stage = pane.stage;
    const StageRecord& rec = doc.records[int(stage)];
    const DistortionSummary& m = rec.result.metrics;
    // 3 significant digits where 3 decimals would be wide (a circle stage's QC can reach 1e8).
    const char* format = m.qc_mean < 1e4 ? "mean QC %.3f  |log A| %.3f" : "mean QC %.3g  |log A| %.3f";
    ImGui::Text(format, m.qc_mean, m.area_log_abs_mean);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("area-weighted means over the faces (METRICS.md): QC = s1/s2 (1: conformal),\n"
                          "|log A| of the normalized UV / 3D area ratio (0: area kept); p95 in the table");
    const float used = ImGui::GetItemRectMax().x - pane.rect.x;
    fault_summary(m, rec.result.diagnostics, pane.rect.w - 24 - used);
    // A fallback repair is of an earlier stage's map: said here too, as the pane beside may
    // show the stage it was not made from.
    if (stage == Stage::Repaired && rec.source && *rec.source != doc.params.repair_source())
        ImGui::TextColored(kWarningColor, "repaired from %s's map (%s's repair fell short)", stage_name(*rec.source),
                           stage_name(doc.params.repair_source()));
    if (const std::string what = outdated(doc, stage); !what.empty()) {
        // A run that refused the mesh as it is (an annulus cut) would refuse it again.
        const std::string state = !doc.check.is_disk       ? "it is no disk now"
                                  : ctx.runner.busy()      ? "running"
                                  : refused_as_is(doc)     ? "not run: see the error in the sidebar"
                                                           : "Run (R) updates it";
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + pane.rect.w - 40);
        ImGui::TextColored(kWarningColor, "outdated: %s changed (%s)", what.c_str(), state.c_str());
        ImGui::PopTextWrapPos();
    }
}

// Why a pane has no map: separate pieces, no cut yet, not run yet, or no mesh.
void no_map_status(const PanelContext& ctx, const PaneState& pane, bool active, ViewState& view, Actions& actions) {
    if (!ctx.doc) {
        ImGui::TextDisabled("no mesh: Open (Ctrl+O) or drop a mesh file on the window");
    } else if (ctx.doc->check.pieces > 1) {  // no cut can join them
        // Short: the sidebar and the message say what to do (four panes had repeated it all).
        ImGui::TextDisabled("no map: %d separate pieces", ctx.doc->check.pieces);
    } else if (!ctx.doc->check.is_disk) {
        ImGui::TextDisabled("no map yet: the mesh needs a cut");
        if (active) cut_buttons(view, actions);
    } else if (!outdated(*ctx.doc, pane.stage).empty()) {  // asked for since the last run
        ImGui::TextDisabled("not computed yet: %s", ctx.runner.busy() ? "running" : "Run (R) computes it");
    } else {
        ImGui::TextDisabled("stage %s", state_name(ctx.doc->records[int(pane.stage)].state));
    }
}

void pane_overlay(const PanelContext& ctx, ViewState& view, int i, Actions& actions) {
    PaneState& pane = view.panes[i];
    char name[24];
    std::snprintf(name, sizeof name, "##pane%d", i);
    ImGui::SetNextWindowPos(ImVec2(pane.rect.x + 6, pane.rect.y + 6));
    ImGui::SetNextWindowBgAlpha(0.85f);  // at 0.55 its green "valid" was hard to read over a light checker
    ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                    ImGuiWindowFlags_NoMove);
    const bool file_map = ctx.doc && !ctx.doc->file_map.empty();
    const bool active = i == view.active_pane;
    stage_and_view_controls(pane, file_map);
    if (ctx.doc && (file_map || ctx.doc->records[int(pane.stage)].state == StageState::Done)) {
        map_summary(ctx, pane);
        if (!ctx.doc->check.is_disk && active) cut_buttons(view, actions);
    } else {
        no_map_status(ctx, pane, active, view, actions);
    }
    if (view.cut_tool) preview_line(view, pane.rect);
    pane.header_bottom = 6 + ImGui::GetWindowHeight();
    ImGui::End();
    if (view.color != ColorMode::Checker && ctx.scene.has_stage(pane.stage))
        colorbar(view, shown_range(view, ctx.ranges, pane.stage), own_range(view, ctx.ranges, pane.stage), pane.rect);
    if (active && view.pane_count > 1)
        ImGui::GetBackgroundDrawList()->AddRect(ImVec2(pane.rect.x + 1, pane.rect.y + 1),
                                                ImVec2(pane.rect.x + pane.rect.w - 1, pane.rect.y + pane.rect.h - 1),
                                                IM_COL32(90, 140, 220, 200), 0, 0, 2.0f);
}

}  // namespace

void draw_pane_overlays(const PanelContext& ctx, ViewState& view, Actions& actions) {
    for (int i = 0; i < view.pane_count; ++i) pane_overlay(ctx, view, i, actions);
}

void draw_confirm(const Rect& panes, ViewState& view, Actions& actions) {
    if (!view.confirm) return;
    ImGui::SetNextWindowPos(ImVec2(panes.x + 0.5f * panes.w, panes.y + 0.4f * panes.h), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(panes.w - 40.0f, 560.0f), 0));
    ImGui::PushStyleColor(ImGuiCol_Border, kWarningColor);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 2.0f);
    ImGui::Begin("##confirm", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped("%s", view.confirm_question.c_str());
    if (ImGui::Button(view.confirm_yes.c_str())) {
        actions.push_back(*view.confirm);
        view.confirm.reset();
    }
    remember_widget(view, "confirm_replace");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) view.confirm.reset();
    remember_widget(view, "confirm_cancel");
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
}

void draw_alert(const Rect& panes, ViewState& view) {
    if (view.alert.empty()) return;
    const bool error = view.alert.rfind("error", 0) == 0;
    const float width = std::min(panes.w - 40.0f, 620.0f);
    // Low in the panes, clear of their headers (up to three lines) and of the colorbars below.
    ImGui::SetNextWindowPos(ImVec2(panes.x + 0.5f * panes.w, panes.y + panes.h - 76), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(width, 0));
    ImGui::PushStyleColor(ImGuiCol_Border, error ? kErrorColor : kWarningColor);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 2.0f);
    ImGui::Begin("##alert", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoMove);
    ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorColor : kWarningColor);
    ImGui::TextWrapped("%s", view.alert.c_str());
    ImGui::PopStyleColor();
    if (ImGui::Button("OK")) view.alert.clear(), view.alerts_unseen = 0;
    remember_widget(view, "alert_ok");
    ImGui::SameLine();
    // Three bad exports in a row had left only the last on screen, the others below the fold.
    if (view.alerts_unseen > 0)
        ImGui::TextDisabled("(%d earlier %s under Messages)", view.alerts_unseen, view.alerts_unseen == 1 ? "message" : "messages");
    else
        ImGui::TextDisabled("(also under Messages)");
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
}

}  // namespace bfree::viewer
