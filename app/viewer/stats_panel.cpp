// The statistics strip: the per-stage table, the histogram and the paper's Fig. 6 curves.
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

// A count, in the flip colour when not zero: detection's numbers stand out.
void fault_cell(int count) {
    ImGui::TableNextColumn();
    if (count > 0) ImGui::TextColored(kFaultColor, "%d", count);
    else ImGui::Text("0");
}

// A distortion value in a table cell: 4 decimals, or 3 significant digits where that would be
// wide (a circle stage's qc_mean can reach 1e8).
void value_cell(double v) {
    ImGui::TableNextColumn();
    if (std::abs(v) < 1e4) ImGui::Text("%.4f", v);
    else ImGui::Text("%.3g", v);
}

// Compact, so that every column fits beside the histogram in a 1280-pixel window (with the
// crossings last, they were cut off there); the headers' tooltips say what each one counts.
// `scroll`: the table is narrower than its columns (a small window), which then scroll
// sideways with the stage names kept in view.
void metrics_table(const Document& d, bool scroll) {
    ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
    if (scroll) flags |= ImGuiTableFlags_ScrollX;
    const ImVec2 size(0, scroll ? -ImGui::GetTextLineHeightWithSpacing() : 0);  // the caption below stays
    if (!ImGui::BeginTable("metrics", 10, flags, size)) return;
    if (scroll) ImGui::TableSetupScrollFreeze(1, 0);
    const char* columns[][2] = {
        {"stage", "pipeline stage"},
        {"s", "seconds of its solve"},
        {"flip", "flipped faces: UV orientation opposite to the one carrying more 3D area"},
        {"degen", "degenerate faces: UV area zero (to 1e-12 of the longest edge squared) or not finite"},
        {"crossings", "UV boundary self-intersections (pairs of crossing boundary edges)"},
        {"qc mean", "conformal distortion s1/s2, mean weighted by 3D area (METRICS.md)"},
        {"qc p95", "conformal distortion s1/s2, 95th percentile by 3D area"},
        {"|log A|", "area distortion: mean |log| of the normalized UV / 3D area ratio"},
        {"angle\xC2\xB0", "angle error: mean over corners of |UV angle - 3D angle|, degrees"},
        {"sym dir", "symmetric Dirichlet energy, (s1^2 + s2^2 + s1^-2 + s2^-2) / 4 at equal total area (1: isometry)"}};
    for (const auto& c : columns) ImGui::TableSetupColumn(c[0]);
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    for (int c = 0; c < 10; ++c) {
        ImGui::TableSetColumnIndex(c);
        ImGui::TableHeader(columns[c][0]);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", columns[c][1]);
    }
    const int rows = d.file_map.empty() ? kNumStages : 1;  // the file's own map: one row
    for (int k = 0; k < rows; ++k) {
        const StageRecord& r = d.records[k];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        const glm::vec3 c = stage_color(k);
        ImGui::TextColored(ImVec4(c.r, c.g, c.b, 1), "%s", d.file_map.empty() ? kStageNames[k] : "file map");
        if (r.state == StageState::Done && ImGui::IsItemHovered())  // the report's other numbers
            ImGui::SetTooltip("qc max %.4g, |log A| p95 %.4f over %d faces", r.result.metrics.qc_max, r.result.metrics.area_log_abs_p95,
                              r.result.metrics.faces);
        if (r.state != StageState::Done) {
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", stage_state_text(d, Stage(k)));  // as the stage list says it
            continue;
        }
        const DistortionSummary& m = r.result.metrics;
        ImGui::TableNextColumn();
        if (d.file_map.empty()) ImGui::Text("%.3f", r.result.seconds);
        else ImGui::TextDisabled("-");  // read, not computed
        fault_cell(m.flipped);
        fault_cell(m.degenerate);
        fault_cell(m.boundary_self_intersections);
        value_cell(m.qc_mean);
        value_cell(m.qc_p95);
        value_cell(m.area_log_abs_mean);
        ImGui::TableNextColumn(); ImGui::Text("%.2f", m.angle_err_mean_deg);
        ImGui::TableNextColumn(); ImGui::Text("%.3g", m.sym_dirichlet);
    }
    ImGui::EndTable();
}

void histogram(const PanelContext& ctx, const ViewState& view, float width) {
    const ColorMode mode = view.color == ColorMode::Checker ? ColorMode::QC : view.color;
    const Stage stage = view.panes[view.active_pane].stage;
    const Document& d = *ctx.doc;
    ImGui::Text("%s, pane %d (%s)", quantity_label(mode), view.active_pane + 1,
                d.file_map.empty() ? kStageNames[int(stage)] : "file map");
    if (d.records[int(stage)].state != StageState::Done) {
        const StageState state = d.records[int(stage)].state;
        const std::string text = stage_state_text(d, stage);
        const char* why = text == "skipped"                 ? " (not asked for: Pipeline options)"
                          : d.check.pieces > 1               ? " (no map: the mesh is in separate pieces)"
                          : !d.check.is_disk                 ? " (no map until the mesh is cut into a disk)"
                          : state == StageState::Stale       ? " (Run computes it)"
                                                             : "";
        ImGui::TextDisabled("stage %s%s", text.c_str(), why);
        return;
    }
    ViewState as_shown = view;
    as_shown.color = mode;
    const ValueRange r = shown_range(as_shown, ctx.ranges, stage);
    constexpr int kBins = 48;
    float bins[kBins] = {};
    int outliers = 0;  // beyond the range, counted in an end bin
    for (float v : face_values(d.distortion[int(stage)], mode)) {
        bins[std::min(int(colorbar_position(v, r) * kBins), kBins - 1)] += 1;
        outliers += !(v >= r.lo && v <= r.hi);
    }
    ImGui::PlotHistogram("##hist", bins, kBins, 0, nullptr, 0.0f, FLT_MAX, ImVec2(width, 86));
    // The range as an axis under the bars (as an overlay the tallest bars hid it).
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%.3g", r.lo);
    std::snprintf(hi, sizeof hi, "%.3g", r.hi);
    const float left = ImGui::GetCursorPosX();
    ImGui::TextUnformatted(lo);
    // The note between the ends where it fits (at 700 pixels wide it ran into both).
    char note[64];
    std::snprintf(note, sizeof note, outliers == 1 ? "end bins include 1 outlier" : "end bins include %d outliers", outliers);
    const float spare = width - ImGui::CalcTextSize(lo).x - ImGui::CalcTextSize(hi).x - ImGui::CalcTextSize(note).x;
    if (spare > 4 * ImGui::GetStyle().ItemSpacing.x) {
        ImGui::SameLine(left + 0.5f * (width - ImGui::CalcTextSize(note).x));
        ImGui::TextDisabled("%s", note);
    }
    ImGui::SameLine(left + width - ImGui::CalcTextSize(hi).x);
    ImGui::TextUnformatted(hi);
}

// Fig. 6 of the paper: one curve per stage along the face sequence.
// An axis label on a dark patch, so that it stays readable over the curves.
void plot_label(ImDrawList* dl, ImVec2 at, float value) {
    char label[32];
    std::snprintf(label, sizeof label, "%.2g", value);
    const ImVec2 size = ImGui::CalcTextSize(label);
    dl->AddRectFilled(at, ImVec2(at.x + size.x + 4, at.y + size.y), IM_COL32(30, 32, 38, 220));
    dl->AddText(ImVec2(at.x + 2, at.y), IM_COL32(200, 200, 200, 255), label);
}

void curve_plot(const char* title, const std::array<std::vector<float>, kNumStages>& curves, float lo, float hi,
                ImVec2 size) {
    ImGui::TextUnformatted(title);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    dl->PushClipRect(p, ImVec2(p.x + size.x, p.y + size.y), true);
    dl->AddRectFilled(p, ImVec2(p.x + size.x, p.y + size.y), IM_COL32(30, 32, 38, 255));
    const float y1 = p.y + size.y * (1 - (1 - lo) / (hi - lo));
    dl->AddLine(ImVec2(p.x, y1), ImVec2(p.x + size.x, y1), IM_COL32(120, 120, 120, 255));
    for (int k = 0; k < kNumStages; ++k) {
        const auto& c = curves[k];
        for (size_t i = 1; i < c.size(); ++i) {
            auto at = [&](size_t j) {
                const float t = std::clamp((c[j] - lo) / (hi - lo), 0.0f, 1.0f);
                return ImVec2(p.x + size.x * float(j) / float(c.size() - 1), p.y + size.y * (1 - t));
            };
            dl->AddLine(at(i - 1), at(i), to_u32(stage_color(k)), 1.2f);
        }
    }
    // The "1" line's label moves right where it would cover the bottom or top one (0.8 .. 2: 17
    // pixels above the bottom).
    const float font = ImGui::GetFontSize(), label_y = y1 - 0.5f * font;
    const bool crowded = label_y + font > p.y + size.y - font || label_y < p.y + font;
    plot_label(dl, p, hi);
    plot_label(dl, ImVec2(p.x + (crowded ? 3.0f * font : 0.0f), label_y), 1.0f);
    plot_label(dl, ImVec2(p.x, p.y + size.y - font), lo);
    dl->PopClipRect();
    ImGui::Dummy(size);
    // The legend: the stage list's numbers in their curves' colours (stages without results draw no curve).
    ImGui::TextDisabled("faces in order; stages");
    for (int k = 0; k < kNumStages; ++k) {
        if (curves[k].empty()) continue;
        ImGui::SameLine();
        const glm::vec3 c = stage_color(k);
        ImGui::TextColored(ImVec4(c.r, c.g, c.b, 1), "%d", k);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kStageNames[k]);
    }
}

}  // namespace

void draw_stats(const PanelContext& ctx, const Rect& rect, ViewState& view) {
    begin_fixed("Statistics", rect);
    if (!ctx.doc) {
        ImGui::End();
        return;
    }
    // The table's natural width where the plots keep 280 pixels, else a share of the window.
    constexpr float kTableWidth = 640, kPlotsWidth = 280;
    const float avail = ImGui::GetContentRegionAvail().x;
    const float table_w = std::min(kTableWidth, std::max(avail - kPlotsWidth, 0.55f * avail));
    ImGui::BeginChild("table", ImVec2(table_w, 0));
    metrics_table(*ctx.doc, table_w < kTableWidth);
    const int k = first_outdated(*ctx.doc);
    if (k < kNumStages && ctx.runner.busy())
        ImGui::TextDisabled("from %s on: the run going on updates these maps", kStageNames[k]);
    else if (k < kNumStages)
        ImGui::TextColored(kWarningColor, "outdated from %s on: %s changed since these maps were computed", kStageNames[k],
                           outdated(*ctx.doc, Stage(k)).c_str());
    else ImGui::TextDisabled("flipped faces: magenta; degenerate: dark grey; every fault outlined (UV), dotted where tiny");
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("plots", ImVec2(0, 0));
    const float w = ImGui::GetContentRegionAvail().x;
    auto tab_flags = [&](int tab) { return view.plot_request == tab ? ImGuiTabItemFlags_SetSelected : 0; };
    if (ImGui::BeginTabBar("plots")) {
        if (ImGui::BeginTabItem("histogram", nullptr, tab_flags(0))) {
            histogram(ctx, view, w);
            ImGui::EndTabItem();
        }
        // The paper's Fig. 6: per-face ratios along the face sequence, one curve per stage.
        if (ImGui::BeginTabItem("area ratio", nullptr, tab_flags(1))) {
            curve_plot("UV / 3D area per face (normalized)", ctx.curves.area_ratio, 0.0f, 3.0f, ImVec2(w, 100));
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("angle ratio", nullptr, tab_flags(2))) {
            curve_plot("largest UV / 3D corner angle per face", ctx.curves.angle_ratio, 0.8f, 2.0f, ImVec2(w, 100));
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    view.plot_request = -1;
    ImGui::EndChild();
    ImGui::End();
}

}  // namespace bfree::viewer
