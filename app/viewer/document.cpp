#include "app/viewer/document.h"

#include <cstdio>
#include <cstring>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "app/io/atomic_file.h"
#include "app/io/file_set.h"
#include "app/io/mesh_loader.h"
#include "core/cut/auto_cut.h"
#include "core/cut/cut_io.h"
#include "core/cut/uv_seams.h"
#include "core/error.h"
#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"
#include "core/mesh/mesh_io.h"
#include "core/param/stage_result.h"

namespace bfree::viewer {
namespace {

std::string job_name(const Document& doc) {
    // Edges, not polylines: a loaded or automatic cut's polylines are its chains between branch
    // points, a count no one drew.
    const Eigen::Index edges = doc.cut.edges().rows();
    if (edges == 0) return file_name_of(doc.path);
    return file_name_of(doc.path) + " cut along " + std::to_string(edges) + (edges == 1 ? " edge" : " edges");
}

// A file whose texture seams cut its welded mesh into a disk (seam_cut) gets those seams as its
// cut, so that Run works at once and computes the map the file has (a re-imported export had
// needed a new cut; one with its holes cut open had come back with them free).
void cut_along_file_seams(Document& doc, const MeshFile& file) {
    const EdgeList seams = seam_cut(doc.mesh, file.FUV);
    if (seams.rows() == 0) return;
    doc.cut.set(SeamChains(seams, doc.mesh.num_vertices()).polylines(), {});
    cut_changed(doc);
    doc.cut_from_seams = true;
}

// The file's own map as what is on screen: its UV vertices become the disk's vertices (seams
// where the file has them), measured like a stage.
void show_file_map(Document& doc, const MeshFile& file) {
    if (file.FUV.rows() != doc.mesh.num_faces() || !file.UV.allFinite()) return;
    doc.disk.mesh.F = file.FUV;
    doc.disk.to_original.assign(file.UV.rows(), 0);
    for (int f = 0; f < file.FUV.rows(); ++f)
        for (int c = 0; c < 3; ++c) doc.disk.to_original[file.FUV(f, c)] = doc.mesh.F(f, c);
    doc.disk.mesh.V.resize(file.UV.rows(), 3);
    for (int u = 0; u < file.UV.rows(); ++u) doc.disk.mesh.V.row(u) = doc.mesh.V.row(doc.disk.to_original[u]);
    StageRecord rec;
    rec.state = StageState::Done;
    rec.result.UV = file.UV;
    FaceDistortion d = face_distortion(doc.disk.mesh.V, doc.disk.mesh.F, file.UV, doc.disk.mesh.F);
    orient_per_island(d, doc.mesh.F, file.UV, file.FUV);  // an atlas' mirrored islands are no flips (the CLI's metrics too)
    rec.result.diagnostics = diagnose(d, boundary_self_intersections(doc.disk.mesh.F, file.UV), &rec.result.metrics);
    for (int k = 0; k < kNumStages; ++k) {
        doc.records[k] = rec;
        doc.distortion[k] = d;
    }
    doc.file_map = "texture coordinates of " + file_name_of(doc.path);
    ++doc.result_revision;
}

// The viewer reads plain files only: a named pipe had frozen its window until something wrote
// to it (the CLI reads pipes, as Unix tools do).
void require_plain_file(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status))
        throw IoError(path + ": not a regular file (a pipe, socket or device); bfree-view opens files");
}

}  // namespace

std::unique_ptr<Document> load_document(const std::string& mesh_path, const std::string& cut_path) {
    auto doc = std::make_unique<Document>();
    doc->path = mesh_path;
    require_plain_file(mesh_path);
    MeshFile file = load_mesh_file(mesh_path);  // OBJ/OFF/PLY/STL and glTF/GLB
    doc->mesh = file.mesh;
    doc->frame = display_frame(doc->mesh.V, referenced_vertices(doc->mesh));
    doc->report = inspect(doc->mesh);
    doc->file_notes = file.notes;
    if (const int unused = doc->report.unreferenced_vertices; unused > 0)
        doc->file_notes.push_back(std::to_string(unused) + (unused == 1 ? " vertex" : " vertices") +
                                  " in no face, left out of the view");
    require_clean(doc->report, mesh_path, file.origin);
    doc->graph = std::make_unique<EdgeGraph>(doc->mesh);
    doc->picker = std::make_unique<Picker>(doc->mesh, doc->frame);
    if (!cut_path.empty()) load_cut(*doc, cut_path);
    else cut_changed(*doc);
    if (cut_path.empty()) cut_along_file_seams(*doc, file);
    show_file_map(*doc, file);
    doc->saved_cut_revision = doc->cut_revision;
    return doc;
}

namespace {

// " (its header says it is a cut of hand.off)" where a bfree cut file names another mesh: an
// index out of range or "not an edge" alone does not say the file belongs elsewhere.
std::string made_for_note(const std::string& cut_path, const std::string& mesh_path) {
    std::ifstream in(cut_path);
    std::string line;
    if (!std::getline(in, line) || line.rfind("# bfree", 0) != 0) return "";
    const size_t at = line.find(" cut of ");
    if (at == std::string::npos) return "";
    // The path ends at the mesh extension ("of /x/My Models/hand.off, landmarks 1 2"; bfree-view
    // writes the path alone).
    const std::string named = line.substr(at + 8), lower = lowered(named);
    size_t end = std::string::npos;
    for (const char* ext : {".off", ".obj", ".ply", ".stl", ".gltf", ".glb"})
        for (size_t k = lower.find(ext); k != std::string::npos; k = lower.find(ext, k + 1))
            if (const size_t after = k + std::strlen(ext); after == lower.size() || std::strchr(" ,)", lower[after]))
                end = std::min(end, after);
    if (end == std::string::npos) return "";
    const std::string name = std::filesystem::path(named.substr(0, end)).filename().string();
    if (name.empty() || name == std::filesystem::path(mesh_path).filename().string()) return "";
    return " (its header says it is a cut of " + name + ")";
}

}  // namespace

void load_cut(Document& doc, const std::string& path) {
    try {
        require_plain_file(path);
        const CutFile file = read_cut_file(path, doc.mesh.num_vertices());
        if (file.edges.rows() > 0) {
            const EdgeList edges = checked_cut_edges(path, file.edges, edge_incidence(doc.mesh.F).E);
            doc.cut.set(SeamChains(edges, doc.mesh.num_vertices()).polylines(), {});
        } else if (std::vector<std::vector<int>> polylines = joined_picks(path, file, *doc.graph); !polylines.empty()) {
            // .paths picks or selection landmarks: kept as picks, so the cut stays editable
            std::vector<int> picks = file.picks.empty() ? file.landmarks : std::vector<int>{};
            for (const std::vector<int>& line : file.picks) picks.insert(picks.end(), line.begin(), line.end());
            // Picks that join into no edge ("path 5 5") would replace the cut on screen by none.
            if (std::none_of(polylines.begin(), polylines.end(), [](const auto& l) { return l.size() >= 2; }))
                throw IoError(path + ": cut file's picks join into no edge (each path needs two different vertices)");
            doc.cut.set(std::move(polylines), std::move(picks));
        } else {
            throw IoError(path + ": cut file names no edges");
        }
    } catch (const IoError& e) {
        // Read as a cut by its name (a dropped notes.txt too): the message says so.
        throw IoError(std::string("cut not loaded: ") + e.what() + made_for_note(path, doc.path));
    }
    cut_changed(doc);
    doc.saved_cut_revision = doc.cut_revision;
}

void save_cut(const Document& doc, const std::string& path) {
    // In the format the name asks for, as `bfree cut -o` writes (an edge list named .paths had
    // been unreadable). A .paths file gets each polyline's whole vertex chain: consecutive
    // vertices are neighbours, whose shortest path is their edge, so it reads back the same cut.
    const std::string comment = "bfree-view cut of " + doc.path;
    const std::string text = cut_format(path) == CutFormat::Selection ? format_selection(doc.cut.edges())
                             : cut_format(path) == CutFormat::Paths   ? format_paths(doc.cut.polylines(), comment)
                                                                      : format_edge_list(doc.cut.edges(), comment);
    write_file_atomic(path, [&](std::ostream& out) { out << text; });
}

std::string auto_cut(Document& doc, int landmarks, bool cut_holes) {
    // Any connected manifold: landmark tree when closed genus 0, tree-cotree through handles and
    // branches to far extremities, an annulus's hole joined to the outer loop (every hole's with
    // cut_holes).
    const AutoCut cut = bfree::auto_cut(doc.mesh, {landmarks, cut_holes});
    doc.cut.set(cut.paths, cut.landmarks);
    cut_changed(doc);
    // Free holes are a failure mode of the stages (README, known failure modes), so the way to
    // cut them is named.
    const size_t loops = doc.check.after.boundary_loops.size();
    if (loops < 3 || cut_holes) return cut.method;
    return cut.method + "; its " + std::to_string(loops - 1) + " holes stay free (\"Auto cut joins the holes too\" cuts them)";
}

void drop_file_seams(Document& doc) {
    doc.cut.clear();
    cut_changed(doc);
    doc.cut_from_seams = false;
    doc.saved_cut_revision = doc.cut_revision;
}

void cut_changed(Document& doc) {
    const EdgeList edges = doc.cut.edges();
    doc.check = check_cut(doc.mesh, edges);
    doc.seams = SeamChains(edges, doc.mesh.num_vertices());
    ++doc.cut_revision;
}

PipelineJob rebuild_job(const Document& doc) {
    PipelineJob job;
    job.mesh = doc.mesh;
    job.edges = doc.cut.edges();
    job.params = doc.params;
    job.name = job_name(doc);
    job.tag = doc.generation;
    job.cut_revision = doc.cut_revision;
    return job;
}

PipelineJob continue_job(Document& doc, PipelineJob::Mode mode) {
    if (!doc.pipeline) {
        PipelineJob job = rebuild_job(doc);
        job.mode = mode;
        return job;
    }
    PipelineJob job;
    job.mode = mode;
    job.pipeline = std::move(doc.pipeline);
    job.disk = doc.disk;
    job.name = job_name(doc);
    job.tag = doc.generation;
    job.cut_revision = doc.results_cut_revision;
    return job;
}

std::string free_holes_folds(const Document& doc) {
    if (doc.results_cut_revision != doc.cut_revision) return "";
    return holes_fold_text(doc.records, doc.check.after.boundary_loops.size(), doc.results_params.holes);
}

std::string cut_holes_folds(const Document& doc) {
    if (doc.results_cut_revision != doc.cut_revision) return "";
    return holes_cut_fold_text(doc.records, doc.report.boundary_loops.size(), doc.check.after.boundary_loops.size());
}

bool annulus_collapses(const Document& doc) {
    return doc.check.is_disk && doc.check.after.boundary_loops.size() == 2 && doc.params.holes == Holes::Natural;
}

std::string annulus_advice(const Document& doc) {
    return doc.check.message + ": Pipeline's holes: fill, or a path from the hole to the outer boundary";
}

bool holes_can_stay_free(const Document& doc) {
    const size_t loops = doc.report.boundary_loops.size();
    // An annulus's one hole is joined anyway; a handle cut can add loops to a mesh with holes.
    return loops >= 3 || (loops == 2 && doc.report.genus > 0) || doc.check.after.boundary_loops.size() >= 3;
}

std::string adopt_outcome(Document& doc, PipelineOutcome out) {
    doc.last_run_seconds = out.seconds;
    doc.last_run_stages = out.stages_computed;
    doc.last_run_cancelled = out.cancelled;
    doc.stages_reset = false;
    doc.pipeline_error = out.error;
    doc.refused_cut_revision = out.cut_revision;  // the run's, not edits made while it ran
    doc.refused_params = out.params;
    if (!out.pipeline)
        return "error: " + out.error + (doc.result_revision > 0 ? " (the previous results stay on screen)" : "");
    doc.pipeline = std::move(out.pipeline);
    doc.file_map.clear();
    doc.disk = std::move(out.disk);
    doc.results_cut_revision = out.cut_revision;
    if (out.rebuilt) doc.results_edges = out.edges;
    doc.results_params = doc.pipeline->params();
    doc.records = std::move(out.records);
    doc.distortion = std::move(out.distortion);
    ++doc.result_revision;
    std::ostringstream msg;
    if (!out.error.empty()) msg << "error: " << out.error;
    else if (out.cancelled) msg << "pipeline cancelled";
    else {  // seconds as the sidebar shows them
        msg << "pipeline finished in " << std::fixed << std::setprecision(2) << out.seconds << " s";
        const std::string folds = free_holes_folds(doc), cut_open = cut_holes_folds(doc);
        if (!folds.empty()) msg << "; " << folds << " (\"Auto cut joins the holes too\" cuts them)";
        if (!cut_open.empty()) msg << "; " << cut_open << " (many small holes can map better left free)";
    }
    return msg.str();
}

namespace {

// The options on screen are not the ones the results were computed with.
bool options_changed(const Document& doc) { return first_stage_changed(doc.params, doc.results_params) < kNumStages; }

}  // namespace

std::string outdated(const Document& doc, Stage stage) {
    if (doc.result_revision == 0 || !doc.file_map.empty()) return "";
    // Skipped, and the options still switch it off: nothing to catch up on.
    if (doc.records[int(stage)].state == StageState::Skipped && !doc.params.runs(stage)) return "";
    const bool cut = doc.results_cut_revision != doc.cut_revision;
    const bool options = int(stage) >= first_stage_changed(doc.params, doc.results_params);
    return cut && options ? "the cut and the options" : cut ? "the cut" : options ? "the options" : "";
}

std::string outdated(const Document& doc) {
    const int k = first_outdated(doc);
    return k < kNumStages ? outdated(doc, Stage(k)) : "";
}

bool refused_as_is(const Document& doc) {
    return !doc.pipeline_error.empty() && doc.refused_cut_revision == doc.cut_revision &&
           first_stage_changed(doc.params, doc.refused_params) == kNumStages;
}

int first_outdated(const Document& doc) {
    for (int k = 0; k < kNumStages; ++k)
        if (!outdated(doc, Stage(k)).empty()) return k;
    return kNumStages;
}

bool unsaved_cut(const Document& doc) { return doc.cut_revision != doc.saved_cut_revision && doc.cut.edges().rows() > 0; }

const char* stage_state_text(const Document& doc, Stage stage) {
    const StageState state = doc.records[int(stage)].state;
    // "stale" said nothing to a user where no run can compute the stage.
    if (state == StageState::Stale && !doc.params.runs(stage)) return "off";  // not "needs a cut": no cut runs it
    if (state == StageState::Stale) return doc.check.pieces > 1 ? "no map" : !doc.check.is_disk ? "needs a cut" : "to run";
    const bool stale = (state == StageState::Done || state == StageState::Skipped) && !outdated(doc, stage).empty();
    return !stale ? state_name(state) : state == StageState::Done ? "outdated" : "to run";
}

std::string export_refusal(const Document& doc, Stage stage) {
    if (!doc.file_map.empty()) return "Run (R) first: the screen shows the file's own map, no stage of bfree's";
    if (const std::string what = outdated(doc, stage); !what.empty())
        return what + " changed since the maps on screen were computed: " +
               (doc.check.is_disk ? "Run (R) first" : "the cut is no disk now: finish it, then Run (R)");
    const StageRecord& r = doc.records[int(stage)];
    if (r.state != StageState::Done)
        return std::string(stage_name(stage)) + " is " + state_name(r.state) +
               (r.state == StageState::Skipped ? " (not asked for: Pipeline options)" : "");
    return "";
}

bool cut_matches_results(Document& doc) {
    if (doc.result_revision == 0 || !doc.file_map.empty() || !doc.pipeline) return false;
    const EdgeList edges = doc.cut.edges();
    if (edges.rows() != doc.results_edges.rows() || edges != doc.results_edges) return false;
    if (options_changed(doc)) return false;
    doc.results_cut_revision = doc.cut_revision;
    return true;
}

void reset_stages(Document& doc) {
    if (!doc.pipeline) return;
    doc.pipeline->set_mesh(doc.disk.mesh);
    for (int k = 0; k < kNumStages; ++k) {
        doc.records[k] = doc.pipeline->record(Stage(k));
        doc.distortion[k] = FaceDistortion();
    }
    doc.pipeline_error.clear();
    doc.stages_reset = true;
    ++doc.result_revision;
}

Stage final_stage(const Document& doc) { return doc.params.last_stage(); }

std::string duration_text(double seconds) {
    char text[32];
    const double ms = seconds * 1000.0;
    // Fixed decimals by size (%.3g had written 999.6 ms as "1e+03 ms").
    if (ms < 9.995) std::snprintf(text, sizeof text, "%.2f ms", ms);
    else if (ms < 99.95) std::snprintf(text, sizeof text, "%.1f ms", ms);
    else if (ms < 999.5) std::snprintf(text, sizeof text, "%.0f ms", ms);
    else if (seconds < 9.995) std::snprintf(text, sizeof text, "%.2f s", seconds);
    else if (seconds < 99.95) std::snprintf(text, sizeof text, "%.1f s", seconds);
    else std::snprintf(text, sizeof text, "%.0f s", seconds);
    return text;
}

std::string last_run_text(const Document& doc) {
    const std::string seconds = "last run " + duration_text(doc.last_run_seconds) + ": ";
    if (!doc.file_map.empty() || (doc.result_revision == 0 && doc.pipeline_error.empty())) return "not run yet";
    if (doc.stages_reset) return "reset: no stage computed";
    if (!doc.pipeline_error.empty()) return seconds + "stopped (below)";
    const std::string count =
        std::to_string(doc.last_run_stages) + (doc.last_run_stages == 1 ? " stage computed" : " stages computed");
    if (doc.last_run_cancelled) return seconds + "cancelled, " + count;
    if (doc.last_run_stages == 0) return seconds + "every stage was up to date";
    return seconds + count;
}

}  // namespace bfree::viewer
