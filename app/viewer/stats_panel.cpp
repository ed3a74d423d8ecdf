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

// Milliseconds, to 3 significant digits under 100 (pig's stages had all read "0.000" seconds).
void milliseconds_cell(double seconds) {
    const double ms = seconds * 1000.0;
    ImGui::Text(ms >= 100 ? "%.0f" : ms >= 10 ? "%.1f" : "%.2f", ms);
}

// Compact, so that every column fits beside the histogram in a 1280-pixel window (with the
// crossings last, they were cut off there); the headers' tooltips say what each one counts.
// `scroll`: the table is narrower than its columns (a small window), which then scroll
// sideways with the stage names kept in view; `caption`: a line below it stays free.
void metrics_table(const Document& d, bool scroll, bool caption) {
    ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
    if (scroll) flags |= ImGuiTableFlags_ScrollX;
    // The caption below stays; without one, room for the rows and the scrollbar under them (the
    // last row had been under it).
    const float rows_h = (kNumStages + 1) * (ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().CellPadding.y + 1);
    const ImVec2 size(0, !scroll ? 0 : caption ? -ImGui::GetTextLineHeightWithSpacing() : rows_h + ImGui::GetStyle().ScrollbarSize + 2);
    if (!ImGui::BeginTable("metrics", 10, flags, size)) return;
    if (scroll) ImGui::TableSetupScrollFreeze(1, 0);
    const char* columns[][2] = {
        {"stage", "pipeline stage"},
        {"ms", "milliseconds of its solve"},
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
            // As the stage list says it, but no map's reasons as a dash: "needs a cut" had widened
            // the column and pushed the last one out of a 960-pixel window.
            const std::string text = stage_state_text(d, Stage(k));
            ImGui::TextDisabled("%s", text == "needs a cut" || text == "no map" ? "-" : text.c_str());
            continue;
        }
        const DistortionSummary& m = r.result.metrics;
        ImGui::TableNextColumn();
        if (d.file_map.empty()) milliseconds_cell(r.result.seconds);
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

// A label on a dark patch, so that it stays readable over the histogram's bars.
void plot_text(ImDrawList* dl, ImVec2 at, const char* text) {
    const ImVec2 size = ImGui::CalcTextSize(text);
    dl->AddRectFilled(at, ImVec2(at.x + size.x + 4, at.y + size.y), IM_COL32(30, 32, 38, 220));
    dl->AddText(ImVec2(at.x + 2, at.y), IM_COL32(200, 200, 200, 255), text);
}

void histogram(const PanelContext& ctx, const ViewState& view, float width) {
    const ColorMode mode = view.color == ColorMode::Checker ? ColorMode::QC : view.color;
    const Stage stage = view.panes[view.active_pane].stage;
    const Document& d = *ctx.doc;
    ViewState as_shown = view;
    as_shown.color = mode;
    const ValueRange r = shown_range(as_shown, ctx.ranges, stage);
    ImGui::TextWrapped("%s, pane %d (%s)", quantity_label(mode, r).c_str(), view.active_pane + 1,
                d.file_map.empty() ? kStageNames[int(stage)] : "file map");
    if (d.records[int(stage)].state != StageState::Done) {
        const StageState state = d.records[int(stage)].state;
        const std::string text = stage_state_text(d, stage);
        if (d.check.pieces > 1) ImGui::TextDisabled("no map: the mesh is in separate pieces");
        else if (!d.check.is_disk) ImGui::TextDisabled("no map until the mesh is cut into a disk");
        else {
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
            ImGui::TextWrapped("stage %s%s", text.c_str(), text == "skipped"               ? " (not asked for: Pipeline options)"
                                                         : state == StageState::Stale ? " (Run computes it)"
                                                                                      : "");
            ImGui::PopStyleColor();
        }
        return;
    }
    constexpr int kBins = 48;
    float bins[kBins] = {};
    int below = 0, above = 0;  // beyond the range, counted in an end bin
    const FaceDistortion& fd = d.distortion[int(stage)];
    const std::vector<float> values = face_values(fd, mode);
    for (size_t f = 0; f < values.size(); ++f) {
        if (fd.degenerate[f]) continue;  // no QC, area or angles: counted in the table's own column
        const float v = values[f];
        bins[std::min(int(colorbar_position(v, r) * kBins), kBins - 1)] += 1;
        below += v < r.lo;
        above += !(v <= r.lo) && !(v <= r.hi);  // NaN: the top bin, as colorbar_position puts it
    }
    const int outliers = below + above;
    // The end bins hold the faces beyond the range too: where one is the tallest (bunny's circle:
    // 4,894 faces beyond its p95), the scale is the inner bins' and that bar is clipped, its
    // count written over it, so that it does not flatten every other bar.
    const float tallest = *std::max_element(bins, bins + kBins), inner = *std::max_element(bins + 1, bins + kBins - 1);
    const bool clipped = outliers > 0 && inner > 0 && tallest > 1.25f * inner;
    const float scale = clipped ? 1.1f * inner : tallest;
    ImGui::PlotHistogram("##hist", bins, kBins, 0, nullptr, 0.0f, scale, ImVec2(width, 86));
    const char* range_kind = view.manual_range ? "the range typed in the View section"
                             : r.log && view.lock_range
                                 ? "the colour range shared by the panes, log scale (1 to each stage's max, the widest)"
                             : r.log           ? "this stage's colour range, log scale (1 to its max)"
                             : view.lock_range ? "the colour range shared by the panes (each stage's p95 by 3D area, the widest)"
                                               : "this stage's colour range (its p95 by 3D area)";
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("bars: faces per bin, %d bins (tallest %d); x: %s; faces beyond it are counted in the end bins (%d)",
                          kBins, int(tallest), range_kind, outliers);
    // The y scale: the top's count, in the corner away from the tallest bar; a clipped end
    // bar's own count over it.
    const ImVec2 box0 = ImGui::GetItemRectMin(), box1 = ImGui::GetItemRectMax();
    char top[48];
    std::snprintf(top, sizeof top, int(scale) == 1 ? "%d face" : "%d faces", int(scale));
    const int argmax = int(std::max_element(clipped ? bins + 1 : bins, clipped ? bins + kBins - 1 : bins + kBins) - bins);
    const bool right = argmax < kBins / 2;
    const float top_w = ImGui::CalcTextSize(top).x + 6;
    plot_text(ImGui::GetWindowDrawList(), ImVec2(right ? box1.x - top_w : box0.x + 2, box0.y + 1), top);
    if (clipped) {
        for (int e : {0, kBins - 1}) {
            if (bins[e] <= scale) continue;
            std::snprintf(top, sizeof top, "%d", int(bins[e]));
            const float w = ImGui::CalcTextSize(top).x + 4, x = e == 0 ? box0.x + 2 : box1.x - w - 2;
            plot_text(ImGui::GetWindowDrawList(), ImVec2(x, box0.y + 0.5f * (box1.y - box0.y)), top);
        }
    }
    // The range as an axis under the bars (as an overlay the tallest bars hid it).
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%s", range_text(r.lo).c_str());
    std::snprintf(hi, sizeof hi, "%s", range_text(r.hi).c_str());
    const float left = ImGui::GetCursorPosX();
    ImGui::TextUnformatted(lo);
    // The note between the ends where it fits (at 700 pixels wide it ran into both).
    char note[64];
    if (below == 0) std::snprintf(note, sizeof note, "last bar: +%d faces above", above);
    else if (above == 0) std::snprintf(note, sizeof note, "first bar: +%d faces below", below);
    else std::snprintf(note, sizeof note, "end bars: +%d below, +%d above", below, above);
    const float spare = width - ImGui::CalcTextSize(lo).x - ImGui::CalcTextSize(hi).x - ImGui::CalcTextSize(note).x;
    if (outliers > 0 && spare > 4 * ImGui::GetStyle().ItemSpacing.x) {
        ImGui::SameLine(left + 0.5f * (width - ImGui::CalcTextSize(note).x));
        ImGui::TextDisabled("%s", note);
    }
    ImGui::SameLine(left + width - ImGui::CalcTextSize(hi).x);
    ImGui::TextUnformatted(hi);
}

// Fig. 6 of the paper: one curve per stage along the face sequence.
void curve_plot(const char* title, const std::array<std::vector<float>, kNumStages>& curves, float lo, float hi) {
    ImGui::TextUnformatted(title);
    // What the legend leaves (two lines: six stage names wrap at 300 pixels).
    const ImVec2 size(ImGui::GetContentRegionAvail().x,
                      std::max(40.0f, ImGui::GetContentRegionAvail().y - 2 * ImGui::GetTextLineHeightWithSpacing()));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // The y axis' labels in a margin of their own, left of the curves (over them, they had hidden
    // the curves and been hard to read).
    const float font = ImGui::GetFontSize(), margin = ImGui::CalcTextSize("0.8").x + 6;
    const ImVec2 q = ImGui::GetCursorScreenPos(), p(q.x + margin, q.y), area(size.x - margin, size.y);
    dl->PushClipRect(q, ImVec2(q.x + size.x, q.y + size.y), true);
    dl->AddRectFilled(p, ImVec2(p.x + area.x, p.y + area.y), IM_COL32(30, 32, 38, 255));
    const float y1 = p.y + area.y * (1 - (1 - lo) / (hi - lo));
    dl->AddLine(ImVec2(p.x, y1), ImVec2(p.x + area.x, y1), IM_COL32(120, 120, 120, 255));
    for (int k = 0; k < kNumStages; ++k) {
        const auto& c = curves[k];
        for (size_t i = 1; i < c.size(); ++i) {
            auto at = [&](size_t j) {
                const float t = std::clamp((c[j] - lo) / (hi - lo), 0.0f, 1.0f);
                return ImVec2(p.x + area.x * float(j) / float(c.size() - 1), p.y + area.y * (1 - t));
            };
            dl->AddLine(at(i - 1), at(i), to_u32(stage_color(k)), 1.2f);
        }
    }
    auto axis_label = [&](float y, float value) {
        char label[16];
        std::snprintf(label, sizeof label, "%.2g", value);
        dl->AddText(ImVec2(p.x - ImGui::CalcTextSize(label).x - 4, std::clamp(y - 0.5f * font, q.y, q.y + size.y - font)),
                    IM_COL32(200, 200, 200, 255), label);
    };
    axis_label(p.y, hi);
    if (y1 - p.y > font && p.y + area.y - y1 > font) axis_label(y1, 1.0f);  // clear of the ends
    axis_label(p.y + area.y, lo);
    dl->PopClipRect();
    ImGui::Dummy(size);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("x: the faces in file order, each point the mean of 1/%d of them; y: clamped to %.2g .. %.2g",
                          int(std::max_element(curves.begin(), curves.end(), [](const auto& a, const auto& b) {
                                  return a.size() < b.size();
                              })->size()),
                          lo, hi);
    // The legend: the stages' names in their curves' colours (stages without results draw no curve).
    bool first = true;
    for (int k = 0; k < kNumStages; ++k) {
        if (curves[k].empty()) continue;
        const float after = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + ImGui::CalcTextSize(kStageNames[k]).x;
        if (!first && after < ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();  // else wraps
        first = false;
        const glm::vec3 c = stage_color(k);
        ImGui::TextColored(ImVec4(c.r, c.g, c.b, 1), "%s", kStageNames[k]);
    }
}

}  // namespace

namespace {

// `legend`: the fault colours' line under the table (a tab has no room for it).
void table_and_caption(const PanelContext& ctx, bool scroll, bool legend) {
    const int k = first_outdated(*ctx.doc);
    metrics_table(*ctx.doc, scroll, legend || k < kNumStages);
    if (k < kNumStages && ctx.runner.busy())
        ImGui::TextDisabled("from %s on: the run going on updates these maps", kStageNames[k]);
    else if (k < kNumStages)
        ImGui::TextColored(kWarningColor, "outdated from %s on: %s changed since these maps were computed", kStageNames[k],
                           outdated(*ctx.doc, Stage(k)).c_str());
    else if (legend) ImGui::TextDisabled("flipped faces: magenta; degenerate: dark grey; every fault outlined (UV), dotted where tiny");
}

// The plots' tabs; `with_table`: the table is one of them (a window too narrow for both).
void plot_tabs(const PanelContext& ctx, ViewState& view, bool with_table) {
    const float w = ImGui::GetContentRegionAvail().x;
    auto tab_flags = [&](int tab) { return view.plot_request == tab ? ImGuiTabItemFlags_SetSelected : 0; };
    if (ImGui::BeginTabBar("plots")) {
        if (with_table && ImGui::BeginTabItem("table")) {
            table_and_caption(ctx, true, false);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("histogram", nullptr, tab_flags(0))) {
            histogram(ctx, view, w);
            ImGui::EndTabItem();
        }
        // The paper's Fig. 6: per-face ratios along the face sequence, one curve per stage.
        if (ImGui::BeginTabItem("area ratio", nullptr, tab_flags(1))) {
            curve_plot("UV / 3D area per face (normalized)", ctx.curves.area_ratio, 0.0f, 3.0f);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("angle ratio", nullptr, tab_flags(2))) {
            curve_plot("largest UV / 3D corner angle per face", ctx.curves.angle_ratio, 0.8f, 2.0f);
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    view.plot_request = -1;
}

}  // namespace

void draw_stats(const PanelContext& ctx, const Rect& rect, ViewState& view) {
    begin_fixed("Statistics", rect);
    if (!ctx.doc) {
        ImGui::End();
        return;
    }
    // The table at its natural width beside the plots where they keep 200 pixels, else (a
    // 1024-pixel window) the table is one of their tabs, whole: beside them it had scrolled its
    // numbers out of sight.
    constexpr float kTableWidth = 640, kLeastPlotsWidth = 200;
    if (ImGui::GetContentRegionAvail().x < kTableWidth + kLeastPlotsWidth) {
        plot_tabs(ctx, view, true);
        ImGui::End();
        return;
    }
    ImGui::BeginChild("table", ImVec2(kTableWidth, 0));
    table_and_caption(ctx, false, true);
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("plots", ImVec2(0, 0));
    plot_tabs(ctx, view, false);
    ImGui::EndChild();
    ImGui::End();
}

}  // namespace bfree::viewer
