#include "app/viewer/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/io/report.h"

namespace bfree::viewer {
namespace {

constexpr float kSidebarWidth = 330.0f;
constexpr float kStatsHeight = 196.0f;
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBringToFrontOnFocus;
const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kOkColor(0.45f, 0.9f, 0.45f, 1.0f);
const ImVec4 kWarningColor(1.0f, 0.75f, 0.3f, 1.0f);
const ImVec4 kFaultColor(1.0f, 0.3f, 1.0f, 1.0f);  // fault counts: the flip magenta, lightened for text
const char* const kStageNames[kNumStages] = {"circle", "free-conformal", "free-qh", "fixed-qh", "refined", "repaired"};
const char* const kColorNames[kNumColorModes] = {"checkerboard", "conformal (QC)", "area (log)", "angle error"};

ImU32 to_u32(const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); }

// Stage colours of the Fig. 6 curves and the table's first column.
// No stage in pink or magenta: that colour means a fault (flip counts stand beside the names).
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

// Records the last item's rectangle, so tests can click it with xdotool.
void remember_widget(ViewState& view, const char* name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    view.widgets.push_back({name, Rect{a.x, a.y, b.x - a.x, b.y - a.y}});
}

void button_action(const char* label, Actions& actions, Action::Type type, bool enabled = true) {
    if (!enabled) ImGui::BeginDisabled();
    if (ImGui::Button(label)) actions.push_back(make_action(type));
    if (!enabled) ImGui::EndDisabled();
}

void file_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
    if (ctx.doc) {
        const Document& d = *ctx.doc;
        ImGui::TextUnformatted(std::filesystem::path(d.path).filename().string().c_str());
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%d vertices, %d faces, %s", d.report.vertices, d.report.faces, d.report.topology().c_str());
        ImGui::PopStyleColor();
    } else {
        ImGui::TextDisabled("no mesh loaded");
    }
    if (ImGui::Button("Open... (Ctrl+O)")) view.show_open = true;
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (F12)"))
        actions.push_back(make_action(Action::Type::Screenshot, view.screenshot_pane, view.screenshot_path));
    ImGui::SetNextItemWidth(190);
    ImGui::InputText("##shot", &view.screenshot_path);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    const char* targets[] = {"window", "pane 1", "pane 2", "pane 3", "pane 4"};
    int target = view.screenshot_pane + 1;
    if (ImGui::Combo("##target", &target, targets, 1 + view.pane_count)) view.screenshot_pane = target - 1;
}

// The repair's source: by default the last stage, and where its repair leaves faults or squeezed
// faces an earlier one (the Pipeline's fallback); or a stage by name. Stages that will not run are
// greyed out.
bool repair_source_combo(PipelineParams& p) {
    const std::string shown = p.repair_from ? stage_name(*p.repair_from)
                                            : std::string("last stage: ") + stage_name(p.repair_source());
    bool changed = false;
    if (ImGui::BeginCombo("repair from", shown.c_str())) {
        if (ImGui::Selectable("last stage (an earlier one if it fails)", !p.repair_from)) {
            changed = p.repair_from.has_value();
            p.repair_from.reset();
        }
        for (int k = 0; k < int(Stage::Repaired); ++k) {
            const Stage s = Stage(k);
            const bool runs = (s != Stage::FixedQH || p.fixed_qh) && (s != Stage::Refined || p.refine_iterations > 0);
            if (ImGui::Selectable(stage_name(s), p.repair_from == s, runs ? 0 : ImGuiSelectableFlags_Disabled) &&
                p.repair_from != s) {
                p.repair_from = s;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The map the repair starts from. By default the last stage's, and where its repair\n"
                          "leaves faults or squeezed faces the earlier stages' in turn (a warning names the\n"
                          "one taken). A stage chosen here is kept, faults and all.");
    return changed;
}

void params_controls(const PanelContext& ctx, Actions& actions) {
    PipelineParams p = ctx.doc ? ctx.doc->params : PipelineParams{};
    bool changed = false;
    int holes = int(p.holes), weights = int(p.weights), tensor = int(p.tensor);
    ImGui::TextUnformatted("holes");
    ImGui::SameLine(80);
    changed |= ImGui::RadioButton("natural", &holes, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("fill", &holes, 1);
    ImGui::TextUnformatted("weights");
    ImGui::SameLine(80);
    changed |= ImGui::RadioButton("cotan", &weights, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("mean-value", &weights, 1);
    ImGui::TextUnformatted("tensor");
    ImGui::SameLine(80);
    changed |= ImGui::RadioButton("inverse", &tensor, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("literal", &tensor, 1);
    changed |= ImGui::Checkbox("fixed-qh stage", &p.fixed_qh);
    int spacing = int(p.spacing);
    // The label's own width, so that it is not clipped once the sidebar scrolls.
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("circle spacing").x - ImGui::GetStyle().ItemInnerSpacing.x);
    changed |= ImGui::Combo("circle spacing", &spacing, "arc-length\0uniform\0sqrt-length\0");
    ImGui::Separator();
    ImGui::TextDisabled("beyond the paper");
    changed |= ImGui::SliderInt("refine steps", &p.refine_iterations, 0, 50);
    if (p.refine_iterations > 0) {
        int from = p.refine_from == Stage::FreeQH ? 1 : 0;
        changed |= ImGui::Combo("refine from", &from, "free-conformal\0free-qh\0");
        p.refine_from = from ? Stage::FreeQH : Stage::FreeConformal;
    }
    changed |= ImGui::Checkbox("repair flips and overlaps", &p.repair);
    int whole_chart = int(p.repair_whole_chart);
    if (p.repair) {
        changed |= repair_source_combo(p);
        changed |= ImGui::Checkbox("then polish toward 3D", &p.repair_polish);
        changed |= ImGui::Combo("whole chart", &whole_chart, "until settled\0until as good as input\0");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("When the trouble is not local, SCAF maps the whole chart: until it settles,\n"
                              "or only until the chart is as good as the input was (sooner, but often\n"
                              "more distorted).");
    }
    if (!changed) return;
    p.holes = Holes(holes);
    p.weights = Weights(weights);
    p.tensor = Tensor(tensor);
    p.spacing = Spacing(spacing);
    p.repair_whole_chart = WholeChartGoal(whole_chart);
    Action a = make_action(Action::Type::SetParams);
    a.params = p;
    actions.push_back(a);
}


// A stage's notes (the repair's rounds, a mirrored map...) as the tooltip of its last item.
void notes_tooltip(const std::vector<std::string>& notes) {
    if (notes.empty() || !ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    for (const std::string& note : notes) ImGui::TextUnformatted(note.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

// Where a stage fell short ("repair incomplete: 975 faults remain"), under the stage list.
void shortfall_notes(const Document& d) {
    for (int k = 0; k < kNumStages; ++k) {
        if (d.records[k].state != StageState::Done) continue;
        for (const std::string& w : d.records[k].result.diagnostics.warnings) {
            ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
            ImGui::TextWrapped("%s: %s", kStageNames[k], w.c_str());
            ImGui::PopStyleColor();
        }
    }
}

void stage_list(const Document& d) {
    if (!d.file_map.empty()) {
        ImGui::TextWrapped("Showing the %s. Run computes the stages.", d.file_map.c_str());
        return;
    }
    if (!ImGui::BeginTable("stages", 3, ImGuiTableFlags_SizingStretchProp)) return;
    for (int k = 0; k < kNumStages; ++k) {
        const StageRecord& r = d.records[k];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(ImVec4(stage_color(k).r, stage_color(k).g, stage_color(k).b, 1), "%d %s", k, kStageNames[k]);
        ImGui::TableNextColumn();
        const ImVec4 c = r.state == StageState::Done ? kOkColor
                         : r.state == StageState::Failed ? kErrorColor
                                                         : ImVec4(0.7f, 0.7f, 0.7f, 1);
        ImGui::TextColored(c, "%s", state_name(r.state));
        ImGui::TableNextColumn();
        if (r.state == StageState::Done) {
            ImGui::Text("%.3f s%s", r.result.seconds, r.result.diagnostics.notes.empty() ? "" : "  (i)");
            notes_tooltip(r.result.diagnostics.notes);
        }
        // The repair's fallback took an earlier stage's map: say which, under the stage's name.
        if (r.state == StageState::Done && r.source && *r.source != d.params.repair_source()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextDisabled("  from %s", kStageNames[int(*r.source)]);
        }
        if (r.state == StageState::Failed) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
            ImGui::TextWrapped("%s", r.error.c_str());
            ImGui::PopStyleColor();
        }
    }
    ImGui::EndTable();
    shortfall_notes(d);
}

void pipeline_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
    params_controls(ctx, actions);
    ImGui::Checkbox("re-run after edits", &view.auto_run);
    const bool busy = ctx.runner.busy();
    button_action("Run (R)", actions, Action::Type::Run, !busy && ctx.doc);
    remember_widget(view, "run");
    ImGui::SameLine();
    button_action("Step (S)", actions, Action::Type::Step, !busy && ctx.doc);
    remember_widget(view, "step");
    ImGui::SameLine();
    button_action("Reset", actions, Action::Type::Reset, !busy && ctx.doc);
    ImGui::SameLine();
    button_action("Cancel", actions, Action::Type::Cancel, busy);
    if (busy) {
        char label[64];
        const int s = ctx.runner.running_stage();
        std::snprintf(label, sizeof label, "running %s", s >= 0 ? kStageNames[s] : "cut");
        ImGui::ProgressBar(float(ctx.runner.progress()), ImVec2(-1, 0), label);
    } else if (ctx.doc) {
        const Document& d = *ctx.doc;
        if (d.result_revision == 0 && d.pipeline_error.empty()) ImGui::TextDisabled("not run yet");
        else if (!d.pipeline_error.empty()) ImGui::TextDisabled("last run %.2f s: stopped (below)", d.last_run_seconds);
        else if (d.last_run_stages == 0) ImGui::TextDisabled("last run %.2f s: every stage was up to date", d.last_run_seconds);
        else
            ImGui::TextDisabled("last run %.2f s: %d stage%s computed", d.last_run_seconds, d.last_run_stages,
                                d.last_run_stages == 1 ? "" : "s");
    }
    if (!ctx.doc) return;
    if (const std::string what = outdated(*ctx.doc); !what.empty())
        ImGui::TextColored(kWarningColor, "outdated: %s changed since this run", what.c_str());
    stage_list(*ctx.doc);
    if (!ctx.doc->pipeline_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("%s", ctx.doc->pipeline_error.c_str());
        ImGui::PopStyleColor();
    }
}

void view_section(ViewState& view, Actions& actions) {
    ImGui::TextUnformatted("panes");
    ImGui::SameLine(80);
    for (int n : {1, 2, 4}) {
        char label[8];
        std::snprintf(label, sizeof label, "%d", n);
        if (ImGui::RadioButton(label, view.pane_count == n)) set_pane_count(view, n);
        ImGui::SameLine();
    }
    ImGui::NewLine();
    int color = int(view.color);
    ImGui::SetNextItemWidth(-90);
    if (ImGui::Combo("colour", &color, kColorNames, kNumColorModes)) view.color = ColorMode(color);
    if (view.color == ColorMode::Checker) {
        ImGui::SetNextItemWidth(-90);
        ImGui::SliderFloat("cells", &view.checker_cells, 4.0f, 120.0f, "%.0f");
        ImGui::RadioButton("checker", &view.checker_style, 0);
        ImGui::SameLine();
        ImGui::RadioButton("grid", &view.checker_style, 1);
    } else {
        ImGui::Checkbox("same range in all panes", &view.lock_range);
        ImGui::Checkbox("manual range", &view.manual_range);
        if (view.manual_range) {
            ImGui::SetNextItemWidth(-90);
            ImGui::DragFloat2("range", &view.manual.lo, 0.01f);
        }
    }
    ImGui::Checkbox("wireframe (W)", &view.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("flat (L)", &view.flat_shading);
    ImGui::Checkbox("seams and picks", &view.show_seams);
    ImGui::SameLine();
    button_action("Fit (F)", actions, Action::Type::FitAll);
    ImGui::Checkbox("mark faults (M)", &view.mark_faults);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("flipped, degenerate and boundary-crossing faces outlined in magenta over everything (UV)\n"
                          "and dotted where they are specks on screen (UV and 3D): slivers and faces folded\n"
                          "under others show too");
}

void cut_status(const Document& d) {
    const CutCheck& c = d.check;
    if (c.is_disk) ImGui::TextColored(kOkColor, "%s \xE2\x9C\x93  (%d cut edges)", c.message.c_str(), c.cut_edges);
    else {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("%s", c.message.c_str());
        ImGui::PopStyleColor();
    }
}

void cut_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
    ImGui::Checkbox("cut tool: click vertices (C)", &view.cut_tool);
    if (!ctx.doc) return;
    const Document& d = *ctx.doc;
    // The buttons come before the status lines, whose length changes while drawing (the hovered
    // path's check, wrapped messages): buttons below them moved under the pointer.
    button_action("New path (N)", actions, Action::Type::NewPolyline, d.cut.drawing());
    ImGui::SameLine();
    button_action("Undo", actions, Action::Type::Undo, d.cut.can_undo());
    ImGui::SameLine();
    button_action("Redo", actions, Action::Type::Redo, d.cut.can_redo());
    ImGui::SameLine();
    button_action("Clear", actions, Action::Type::ClearCut, !d.cut.polylines().empty());
    if (ImGui::Button("Auto cut")) actions.push_back(make_action(Action::Type::AutoCut, view.auto_cut_landmarks));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-90);
    // 0 lets the shape choose (AutoCutOptions::landmarks); 1 means nothing, so it reads as auto too.
    ImGui::SliderInt("landmarks", &view.auto_cut_landmarks, 0, 12, view.auto_cut_landmarks < 2 ? "auto" : "%d");
    if (view.auto_cut_landmarks == 1) view.auto_cut_landmarks = 0;
    ImGui::SetNextItemWidth(-112);
    ImGui::InputText("##cutfile", &view.cut_path);
    ImGui::SameLine();
    if (ImGui::Button("Save")) actions.push_back(make_action(Action::Type::SaveCut, -1, view.cut_path));
    ImGui::SameLine();
    if (ImGui::Button("Load")) actions.push_back(make_action(Action::Type::LoadCut, -1, view.cut_path));
    ImGui::TextDisabled("%d polylines, %d picks%s", int(d.cut.polylines().size()), int(d.cut.picks().size()),
                        d.cut.drawing() ? ", drawing" : "");
    cut_status(d);
    if (!view.preview_path.empty() && view.preview_checked) {
        ImGui::PushStyleColor(ImGuiCol_Text, view.preview_is_disk ? kOkColor : kErrorColor);
        ImGui::TextWrapped("with the hovered path: %s", view.preview_message.c_str());
        ImGui::PopStyleColor();
    }
}

// Why the map of `stage` cannot be exported now (empty when it can).
std::string export_blocker(const Document* doc, int stage) {
    if (!doc) return "no mesh loaded";
    const StageRecord& r = doc->records[stage];
    if (r.state != StageState::Done)
        return std::string(kStageNames[stage]) + " is " + state_name(r.state) +
               (r.state == StageState::Skipped ? " (not asked for: Pipeline options)" : "");
    if (const std::string what = outdated(*doc); !what.empty())
        return what + " changed since this map was computed: " +
               (doc->check.is_disk ? "Run (R) first" : "the cut is no disk now");
    return "";
}

void export_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
    ImGui::SetNextItemWidth(-90);
    ImGui::InputText("file", &view.export_path);
    ImGui::SetNextItemWidth(-90);
    ImGui::Combo("map", &view.export_stage, kStageNames, kNumStages);
    ImGui::TextUnformatted("colours");
    ImGui::SameLine(80);
    ImGui::RadioButton("none##x", &view.export_heatmap, 0);
    ImGui::SameLine();
    ImGui::RadioButton("QC##x", &view.export_heatmap, 1);
    ImGui::SameLine();
    ImGui::RadioButton("area##x", &view.export_heatmap, 2);
    ImGui::Checkbox("every stage as a UV set (glTF)", &view.export_all_uv);
    const std::string why = export_blocker(ctx.doc, view.export_stage);
    if (!why.empty()) ImGui::BeginDisabled();
    if (ImGui::Button("Export (.glb .gltf .obj)"))
        actions.push_back(make_action(Action::Type::Export, view.export_stage, view.export_path));
    if (!why.empty()) {
        ImGui::EndDisabled();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", why.c_str());
        ImGui::PopStyleColor();
    }
}

void log_section(const ViewState& view) {
    const int n = int(view.messages.size());
    for (int i = std::max(0, n - 3); i < n; ++i) {
        const std::string& m = view.messages[i];
        const bool error = m.rfind("error", 0) == 0, warning = m.rfind("warning", 0) == 0;
        if (error || warning) ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorColor : kWarningColor);
        ImGui::TextWrapped("%s", m.c_str());
        if (error || warning) ImGui::PopStyleColor();
    }
}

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
        if (r.state != StageState::Done) {
            ImGui::TableNextColumn();
            ImGui::TextDisabled("%s", state_name(r.state));
            continue;
        }
        const DistortionSummary& m = r.metrics;
        ImGui::TableNextColumn(); ImGui::Text("%.3f", r.result.seconds);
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
    ImGui::Text("%s, pane %d (%s)", quantity_label(mode), view.active_pane + 1, kStageNames[int(stage)]);
    if (d.records[int(stage)].state != StageState::Done) {
        ImGui::TextDisabled("stage not computed");
        return;
    }
    ViewState as_shown = view;
    as_shown.color = mode;
    const ValueRange r = shown_range(as_shown, ctx.ranges, stage);
    constexpr int kBins = 48;
    float bins[kBins] = {};
    for (float v : face_values(d.distortion[int(stage)], mode)) bins[std::min(int(colorbar_position(v, r) * kBins), kBins - 1)] += 1;
    ImGui::PlotHistogram("##hist", bins, kBins, 0, nullptr, 0.0f, FLT_MAX, ImVec2(width, 86));
    // The range as an axis under the bars (as an overlay the tallest bars hid it).
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%.3g", r.lo);
    std::snprintf(hi, sizeof hi, "%.3g", r.hi);
    const float left = ImGui::GetCursorPosX();
    ImGui::TextUnformatted(lo);
    const char* note = "end bins include outliers";
    ImGui::SameLine(left + 0.5f * (width - ImGui::CalcTextSize(note).x));
    ImGui::TextDisabled("%s", note);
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
    plot_label(dl, p, hi);
    plot_label(dl, ImVec2(p.x, y1 - ImGui::GetFontSize() * 0.5f), 1.0f);
    plot_label(dl, ImVec2(p.x, p.y + size.y - ImGui::GetFontSize()), lo);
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

void colorbar(const ViewState& view, const ValueRange& r, const Rect& pane) {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    const float w = std::min(260.0f, 0.6f * pane.w), h = 14;  // at most 60% of a small pane
    const ImVec2 p(pane.x + pane.w - w - 16, pane.y + pane.h - h - 30);
    dl->AddRectFilled(ImVec2(p.x - 8, p.y - ImGui::GetFontSize() - 8), ImVec2(p.x + w + 8, p.y + h + ImGui::GetFontSize() + 6),
                      IM_COL32(20, 20, 24, 200), 4.0f);
    const render::Colormap map = colormap_of(view.color);
    constexpr int kSteps = 64;
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = p.x + w * i / kSteps, x1 = p.x + w * (i + 1) / kSteps;
        dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1 + 1, p.y + h), to_u32(render::colormap(map, (i + 0.5f) / kSteps)));
    }
    const ImU32 text = IM_COL32(235, 235, 235, 255);
    dl->AddText(ImVec2(p.x, p.y - ImGui::GetFontSize() - 3), text, quantity_label(view.color));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", r.lo);
    dl->AddText(ImVec2(p.x, p.y + h + 2), text, buf);
    std::snprintf(buf, sizeof buf, "%.3g", r.hi);
    dl->AddText(ImVec2(p.x + w - ImGui::CalcTextSize(buf).x, p.y + h + 2), text, buf);
    if (view.color == ColorMode::Area) {
        dl->AddText(ImVec2(p.x + w * 0.5f - ImGui::CalcTextSize("0").x * 0.5f, p.y + h + 2), text, "0");
    }
    // Legend of the flip colour, right-aligned above the bar.
    const char* flip = "flipped";
    const ImVec2 fs = ImGui::CalcTextSize(flip);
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
    if (ImGui::Button("Auto cut##pane")) actions.push_back(make_action(Action::Type::AutoCut, view.auto_cut_landmarks));
    ImGui::SameLine();
    ImGui::Checkbox("cut tool (C): click vertices##pane", &view.cut_tool);
}

void pane_overlay(const PanelContext& ctx, ViewState& view, int i, Actions& actions) {
    PaneState& pane = view.panes[i];
    char name[24];
    std::snprintf(name, sizeof name, "##pane%d", i);
    ImGui::SetNextWindowPos(ImVec2(pane.rect.x + 6, pane.rect.y + 6));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                    ImGuiWindowFlags_NoMove);
    int stage = int(pane.stage);
    ImGui::SetNextItemWidth(140);
    if (ImGui::Combo("##stage", &stage, kStageNames, kNumStages)) {
        pane.stage = Stage(stage);
        pane.fit_uv_pending = true;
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
    if (ctx.doc && (!ctx.doc->file_map.empty() || ctx.doc->records[stage].state == StageState::Done)) {
        const DistortionSummary& m = ctx.doc->records[stage].metrics;
        // 3 significant digits where 3 decimals would be wide (a circle stage's QC can reach 1e8).
        const char* format = m.qc_mean < 1e4 ? "%sQC %.3f  |log A| %.3f" : "%sQC %.3g  |log A| %.3f";
        ImGui::Text(format, ctx.doc->file_map.empty() ? "" : "file map  ", m.qc_mean, m.area_log_abs_mean);
        const float used = ImGui::GetItemRectMax().x - pane.rect.x;
        fault_summary(m, ctx.doc->records[stage].result.diagnostics, pane.rect.w - 24 - used);
        if (const std::string what = outdated(*ctx.doc); !what.empty()) {
            const std::string state = !ctx.doc->check.is_disk ? "it is no disk now"
                                      : ctx.runner.busy()    ? "running"
                                                             : "Run (R) updates it";
            ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + pane.rect.w - 40);
            ImGui::TextColored(kWarningColor, "outdated: %s changed (%s)", what.c_str(), state.c_str());
            ImGui::PopTextWrapPos();
        }
        if (!ctx.doc->check.is_disk && i == view.active_pane) cut_buttons(view, actions);
    } else if (ctx.doc && !ctx.doc->check.is_disk) {
        ImGui::TextDisabled("no map yet: the mesh needs a cut");
        if (i == view.active_pane) cut_buttons(view, actions);
    } else if (ctx.doc) {
        ImGui::TextDisabled("stage %s", state_name(ctx.doc->records[stage].state));
    } else {
        ImGui::TextDisabled("no mesh: Open... (Ctrl+O) or drop a mesh file on the window");
    }
    ImGui::End();
    if (view.color != ColorMode::Checker && ctx.scene.has_stage(pane.stage))
        colorbar(view, shown_range(view, ctx.ranges, pane.stage), pane.rect);
    if (i == view.active_pane && view.pane_count > 1)
        ImGui::GetBackgroundDrawList()->AddRect(ImVec2(pane.rect.x + 1, pane.rect.y + 1),
                                                ImVec2(pane.rect.x + pane.rect.w - 1, pane.rect.y + pane.rect.h - 1),
                                                IM_COL32(90, 140, 220, 200), 0, 0, 2.0f);
}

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

void draw_sidebar(const PanelContext& ctx, const Rect& rect, ViewState& view, Actions& actions) {
    begin_fixed("bfree-view", rect);
    file_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) pipeline_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) view_section(view, actions);
    if (ImGui::CollapsingHeader("Cut", ImGuiTreeNodeFlags_DefaultOpen)) cut_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("Export")) export_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("Messages", ImGuiTreeNodeFlags_DefaultOpen)) log_section(view);
    ImGui::TextDisabled("H or F1: help and shortcuts");
    ImGui::End();
}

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
    if (const std::string what = outdated(*ctx.doc); !what.empty())
        ImGui::TextColored(kWarningColor, "outdated: %s changed since these maps were computed", what.c_str());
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

void draw_pane_overlays(const PanelContext& ctx, ViewState& view, Actions& actions) {
    for (int i = 0; i < view.pane_count; ++i) pane_overlay(ctx, view, i, actions);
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
    if (ImGui::Button("OK")) view.alert.clear();
    remember_widget(view, "alert_ok");
    ImGui::SameLine();
    ImGui::TextDisabled("(also under Messages)");
    ImGui::End();
    ImGui::PopStyleVar();
    ImGui::PopStyleColor();
}

void draw_help(ViewState& view) {
    if (!view.show_help) return;
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Shortcuts", &view.show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    const char* rows[][2] = {
        {"left drag", "orbit (3D) / pan (UV)"}, {"right or middle drag", "pan"}, {"wheel", "zoom"},
        {"F", "fit all panes"}, {"1 / 2 / 4", "number of panes"}, {"Tab", "next pane (histogram, stage keys)"},
        {"[ / ]", "previous / next stage in the active pane"}, {"V", "3D / UV in the active pane"},
        {"K Q A G", "colour: checker, QC, area, angle"}, {"W / L", "wireframe / flat shading"},
        {"M", "mark faults (outlines, dots) on/off"},
        {"C", "cut tool on/off"}, {"click (cut tool)", "pick a vertex, path follows the mouse"},
        {"N", "start a new polyline"}, {"Ctrl+Z / Ctrl+Y", "undo / redo cut"}, {"R / S", "run / step pipeline"},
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
    ImGui::TextDisabled("mesh (.obj .off .ply .stl) or cut file (edge list, .selection.txt)");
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
