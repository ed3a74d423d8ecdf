// The sidebar: file, pipeline options and stages, view, cut, export, messages.
#include "app/viewer/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>
#include <filesystem>

#include <imgui_stdlib.h>

#include "app/io/report.h"

#include "app/viewer/widgets.h"

namespace bfree::viewer {
namespace {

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
    if (ImGui::Button("Open (Ctrl+O)")) view.show_open = true;
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (F12)"))
        actions.push_back(make_action(Action::Type::Screenshot, view.screenshot_pane, view.screenshot_path));
    ImGui::SameLine();
    // The Export section is below the fold at 1280x800: this opens it and scrolls to it.
    if (ImGui::Button("Export...")) view.show_export = true;
    remember_widget(view, "export_open");
    ImGui::SetNextItemWidth(190);
    path_field("##shot", view.screenshot_path);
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
    // A note's "; "-separated parts (the repair's attempts and rounds) one per line, indented.
    for (const std::string& note : notes) {
        size_t from = 0;
        for (size_t at; (at = note.find("; ", from)) != std::string::npos; from = at + 2) {
            ImGui::TextUnformatted(note.c_str() + from, note.c_str() + at);
            if (from == 0) ImGui::Indent();
        }
        ImGui::TextUnformatted(note.c_str() + from);
        if (from > 0) ImGui::Unindent();
    }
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
        // Done or skipped by the last run, but its options or the cut changed since.
        const bool stale = (r.state == StageState::Done || r.state == StageState::Skipped) && !outdated(d, Stage(k)).empty();
        const ImVec4 c = stale                           ? kWarningColor
                         : r.state == StageState::Done   ? kOkColor
                         : r.state == StageState::Failed ? kErrorColor
                                                         : ImVec4(0.7f, 0.7f, 0.7f, 1);
        ImGui::TextColored(c, "%s", stage_state_text(d, Stage(k)));
        ImGui::TableNextColumn();
        if (r.state == StageState::Done) {
            ImGui::Text("%s%s", duration_text(r.result.seconds).c_str(), r.result.diagnostics.notes.empty() ? "" : "  (i)");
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
    // Separate pieces: no run can map them (the panes say so).
    const bool runnable = !busy && ctx.doc && ctx.doc->check.pieces <= 1;
    button_action("Run (R)", actions, Action::Type::Run, runnable);
    remember_widget(view, "run");
    ImGui::SameLine();
    button_action("Step (S)", actions, Action::Type::Step, runnable);
    remember_widget(view, "step");
    ImGui::SameLine();
    button_action("Reset", actions, Action::Type::Reset, !busy && ctx.doc);
    ImGui::SameLine();
    button_action("Cancel", actions, Action::Type::Cancel, busy);
    if (busy) {
        char label[64];
        const int s = ctx.runner.running_stage();
        std::snprintf(label, sizeof label, "%s%s", s >= 0 ? "running " : "",
                      s >= 0 ? kStageNames[s] : s == PipelineRunner::kMeasuring ? "measuring the maps" : "cutting the mesh");
        // A darker fill than ImGui's yellow, under which its white label had been unreadable
        // (the label sits after the fill's end, over the frame, until the bar is nearly full).
        ImGui::PushStyleColor(ImGuiCol_PlotHistogram, IM_COL32(150, 105, 20, 255));
        ImGui::ProgressBar(float(ctx.runner.progress()), ImVec2(-1, 0), label);
        ImGui::PopStyleColor();
    } else if (ctx.doc) {
        ImGui::TextDisabled("%s", last_run_text(*ctx.doc).c_str());
    }
    if (!ctx.doc) return;
    // While a run goes on it is what brings them up to date: no warning then.
    if (const int k = first_outdated(*ctx.doc); k < kNumStages && !busy) {
        ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
        ImGui::TextWrapped("outdated from %s on: %s changed since this run", kStageNames[k],
                           outdated(*ctx.doc, Stage(k)).c_str());
        ImGui::PopStyleColor();
    }
    stage_list(*ctx.doc);
    if (!ctx.doc->pipeline_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("%s", ctx.doc->pipeline_error.c_str());
        ImGui::PopStyleColor();
    }
}

// Where the shared range is one stage's and dwarfs another pane's own (the 1,600-hole plane's
// circle map, QC to 3,914, beside free-qh's 2.07: that pane all one colour), says what shows both.
void dominated_range_hint(const PanelContext& ctx, const ViewState& view) {
    if (!view.lock_range || view.manual_range) return;
    const ValueRange shared = shown_range(view, ctx.ranges, view.panes[0].stage);
    float smallest = INFINITY;
    for (int p = 0; p < view.pane_count; ++p) {
        const ValueRange own = own_range(view, ctx.ranges, view.panes[p].stage);
        if (own.hi > own.lo) smallest = std::min(smallest, colorbar_position(own.hi, shared));
    }
    if (!(smallest < 0.05f)) return;
    ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
    ImGui::TextWrapped(view.color == ColorMode::QC && !view.qc_log
                           ? "one stage's range dwarfs another pane's: try the log scale, or untick the shared range"
                           : "one stage's range dwarfs another pane's: untick the shared range to see each pane's own");
    ImGui::PopStyleColor();
}

void view_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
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
        // A manual range starts from the one on screen (from 0-1, every QC face had been yellow).
        const ValueRange shown = ctx.doc ? shown_range(view, ctx.ranges, view.panes[view.active_pane].stage) : view.manual;
        if (ImGui::Checkbox("manual range", &view.manual_range) && view.manual_range && shown.hi > shown.lo)
            view.manual = ValueRange{shown.lo, shown.hi};
        if (ctx.doc) dominated_range_hint(ctx, view);
        if (view.color == ColorMode::QC) {
            ImGui::Checkbox("log scale, 1 to max", &view.qc_log);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("QC coloured by its logarithm, from 1 to each stage's largest QC: the p95 range\n"
                                  "gives every face above it the top colour, however distorted");
        }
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
    const bool annulus = annulus_collapses(d);
    if (c.is_disk && !annulus) ImGui::TextColored(kOkColor, "%s \xE2\x9C\x93  (%d cut edges)", c.message.c_str(), c.cut_edges);
    else {
        ImGui::PushStyleColor(ImGuiCol_Text, annulus ? kWarningColor : kErrorColor);
        ImGui::TextWrapped("%s", annulus ? annulus_advice(d).c_str() : c.message.c_str());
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
    if (ImGui::Button("Auto cut")) actions.push_back(auto_cut_action(view.auto_cut_landmarks, view.auto_cut_holes));
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-90);
    // 0 lets the shape choose (AutoCutOptions::landmarks); 1 means nothing, so it reads as auto too.
    ImGui::SliderInt("landmarks", &view.auto_cut_landmarks, 0, 12, view.auto_cut_landmarks < 2 ? "auto" : "%d");
    if (view.auto_cut_landmarks == 1) view.auto_cut_landmarks = 0;
    if (holes_can_stay_free(d)) {
        ImGui::Checkbox("Auto cut joins the holes too", &view.auto_cut_holes);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("every hole joined to the outer boundary by a shortest path, as the CLI's --cut-holes:\n"
                              "holes are where the paper's stages fold (README, known failure modes); CGAL's pig,\n"
                              "head, lion and mech-holes-shark fold with their holes free, and none with them cut");
        const std::string folds = free_holes_folds(d);
        if (!folds.empty()) {
            const StageRecord& repaired = d.records[int(Stage::Repaired)];
            const bool mended = repaired.state == StageState::Done && fault_count(repaired.result.diagnostics) == 0;
            ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
            ImGui::TextWrapped("%s%s: Auto cut with this box ticked joins them", folds.c_str(),
                               mended ? " (mended by the repair)" : "");
            ImGui::PopStyleColor();
        }
        if (const std::string cut_open = cut_holes_folds(d); !cut_open.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
            ImGui::TextWrapped("%s: many small holes can map better left free (Auto cut with this box unticked)",
                               cut_open.c_str());
            ImGui::PopStyleColor();
        }
    }
    ImGui::SetNextItemWidth(-112);
    path_field("##cutfile", view.cut_path);
    ImGui::SameLine();
    if (ImGui::Button("Save")) actions.push_back(make_action(Action::Type::SaveCut, -1, view.cut_path));
    ImGui::SameLine();
    if (ImGui::Button("Load")) actions.push_back(make_action(Action::Type::LoadCut, -1, view.cut_path));
    ImGui::TextDisabled("%d cut edges in %d paths, %d picks%s", int(d.cut.edges().rows()), int(d.cut.polylines().size()),
                        int(d.cut.picks().size()), d.cut.drawing() ? ", drawing" : "");
    cut_status(d);
    if (!view.preview_path.empty() && view.preview_checked) {
        ImGui::PushStyleColor(ImGuiCol_Text, view.preview_is_disk ? kOkColor : kErrorColor);
        ImGui::TextWrapped("with the hovered path: %s", view.preview_message.c_str());
        ImGui::PopStyleColor();
    }
}

void export_section(const PanelContext& ctx, ViewState& view, Actions& actions) {
    ImGui::SetNextItemWidth(-90);
    path_field("file", view.export_path);
    ImGui::SetNextItemWidth(-90);
    // First entry: the last stage computed, as the CLI's -o writes (the repaired map once the
    // repair is on); then each stage by name.
    const std::string final_label =
        std::string("final stage (") + (ctx.doc ? kStageNames[int(final_stage(*ctx.doc))] : "fixed-qh") + ")";
    int choice = view.export_stage + 1;
    const auto item = [&](int i) { return i == 0 ? final_label.c_str() : kStageNames[i - 1]; };
    if (ImGui::BeginCombo("map", item(choice))) {
        for (int i = 0; i <= kNumStages; ++i)
            if (ImGui::Selectable(item(i), i == choice)) view.export_stage = i - 1;
        ImGui::EndCombo();
    }
    ImGui::TextUnformatted("colours");
    ImGui::SameLine(80);
    ImGui::RadioButton("none##x", &view.export_heatmap, 0);
    ImGui::SameLine();
    ImGui::RadioButton("QC##x", &view.export_heatmap, 1);
    ImGui::SameLine();
    ImGui::RadioButton("area##x", &view.export_heatmap, 2);
    ImGui::Checkbox("every stage as a UV set (glTF)", &view.export_all_uv);
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("texture: %d squares a side, the panes' cells (View)", int(std::lround(view.checker_cells)));
    ImGui::PopStyleColor();
    const int stage = view.export_stage >= 0 ? view.export_stage : ctx.doc ? int(final_stage(*ctx.doc)) : int(Stage::FixedQH);
    const std::string why = ctx.doc ? export_refusal(*ctx.doc, Stage(stage)) : "no mesh loaded";
    if (!why.empty()) ImGui::BeginDisabled();
    if (ImGui::Button("Export (.glb .gltf .obj)"))
        actions.push_back(make_action(Action::Type::Export, stage, view.export_path));
    remember_widget(view, "export");
    if (!why.empty()) {
        ImGui::EndDisabled();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", why.c_str());
        ImGui::PopStyleColor();
    }
}

// Every message of the session (the last 200) in a box of about six lines that scrolls: only
// the last three had been shown. A new message scrolls into view; otherwise the box stays where
// the user scrolled it.
void log_section(ViewState& view) {
    ImGui::BeginChild("##messages", ImVec2(0, 6.5f * ImGui::GetTextLineHeightWithSpacing()), true);
    for (const std::string& m : view.messages) {
        const bool error = m.rfind("error", 0) == 0, warning = m.rfind("warning", 0) == 0;
        if (error || warning) ImGui::PushStyleColor(ImGuiCol_Text, error ? kErrorColor : kWarningColor);
        ImGui::TextWrapped("%s", m.c_str());
        if (error || warning) ImGui::PopStyleColor();
    }
    if (view.messages_logged != view.messages_shown) {
        ImGui::SetScrollHereY(1.0f);
        view.messages_shown = view.messages_logged;
    }
    ImGui::EndChild();
}

}  // namespace

void draw_sidebar(const PanelContext& ctx, const Rect& rect, ViewState& view, Actions& actions) {
    begin_fixed("bfree-view", rect);
    file_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) pipeline_section(ctx, view, actions);
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) view_section(ctx, view, actions);
    // The cut's state in its header too: the section's status line is below the fold in
    // windows under 800 pixels high ("###" keeps the header's id as its text changes).
    // Holes left free are named: they are where the stages fold (Auto cut can join them).
    const size_t holes = ctx.doc ? std::max<size_t>(ctx.doc->check.after.boundary_loops.size(), 1) - 1 : 0;
    const std::string disk = holes == 0 ? "disk" : "disk with " + std::to_string(holes) + (holes == 1 ? " hole" : " holes");
    const bool folds = ctx.doc && !free_holes_folds(*ctx.doc).empty();
    const bool folds_cut_open = ctx.doc && !cut_holes_folds(*ctx.doc).empty();
    const bool annulus = ctx.doc && annulus_collapses(*ctx.doc);
    const std::string cut_header = !ctx.doc                  ? "Cut###cut"
                                   : folds                    ? "Cut: " + disk + ", which fold###cut"
                                   : folds_cut_open           ? "Cut: holes cut open, which fold###cut"
                                   : annulus                  ? "Cut: annulus, which collapses###cut"
                                   : ctx.doc->check.is_disk   ? "Cut: " + disk + " \xE2\x9C\x93###cut"
                                   : ctx.doc->check.pieces > 1 ? "Cut: separate pieces###cut"
                                                              : "Cut: no disk yet###cut";
    const bool warn = folds || folds_cut_open || annulus;
    if (warn) ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
    const bool cut_open = ImGui::CollapsingHeader(cut_header.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
    if (warn) ImGui::PopStyleColor();
    if (cut_open) cut_section(ctx, view, actions);
    if (view.show_export) ImGui::SetNextItemOpen(true);
    if (ImGui::CollapsingHeader("Export")) {
        if (view.show_export) ImGui::SetScrollHereY(0.0f);
        view.show_export = false;
        export_section(ctx, view, actions);
    }
    if (ImGui::CollapsingHeader("Messages", ImGuiTreeNodeFlags_DefaultOpen)) log_section(view);
    ImGui::TextDisabled("H or F1: help and shortcuts");
    ImGui::End();
}

}  // namespace bfree::viewer
