#pragma once
// The loaded mesh, the cut being edited and the pipeline results on screen. Loading builds a
// whole new Document, so a failure leaves the current one untouched.
#include <array>
#include <memory>
#include <string>

#include "app/viewer/display_frame.h"
#include "app/viewer/cut_editor.h"
#include "app/viewer/picker.h"
#include "app/viewer/pipeline_runner.h"
#include "app/viewer/seams.h"
#include "core/cut/cut_check.h"
#include "core/mesh/validate.h"

namespace bfree::viewer {

struct Document {
    int generation = 0;  // tags pipeline jobs, so a late result of a closed mesh is dropped
    std::string path;
    Mesh mesh;  // as read; cuts and picks refer to its vertices
    DisplayFrame frame;  // how it is drawn (display_frame.h)
    MeshReport report;
    std::vector<std::string> file_notes;  // what reading it found (polygons triangulated, unused vertices)
    std::unique_ptr<EdgeGraph> graph;
    std::unique_ptr<Picker> picker;

    CutEditor cut;
    CutCheck check;  // of cut.edges(), refreshed after every edit
    SeamChains seams;
    bool cut_from_seams = false;  // the cut was taken from the file's texture seams (re-import)
    int cut_revision = 0;  // bumps on every cut edit (overlays re-upload)
    int saved_cut_revision = 0;  // cut_revision when the cut was last loaded or saved
    int results_cut_revision = -1;  // cut_revision of the cut the results on screen were computed on
    PipelineParams results_params;  // the options they were computed with
    EdgeList results_edges = EdgeList(0, 2);  // and the cut's edges

    PipelineParams params;
    // On screen: the disk the stages were computed on and their results.
    CutMesh disk;
    std::array<StageRecord, kNumStages> records;
    std::array<FaceDistortion, kNumStages> distortion;
    std::unique_ptr<Pipeline> pipeline;  // null while a job holds it
    int result_revision = 0;             // bumps when disk or records change
    std::string pipeline_error;          // last failure, shown in the pipeline panel
    int refused_cut_revision = -1;       // the cut and options of that failure (refused_as_is)
    PipelineParams refused_params;
    double last_run_seconds = 0;
    int last_run_stages = 0;  // stages that run computed (0: all were up to date)
    bool last_run_cancelled = false;
    bool stages_reset = false;  // Reset since the last run: no stage computed
    // Non-empty while the screen shows the texture coordinates the file came with (an exported
    // glTF/OBJ re-imported, or a map made elsewhere) instead of stages; a run replaces them.
    std::string file_map;
};

// Reads and checks the mesh and (optionally) a cut; a file with texture coordinates on every
// face shows them (Document::file_map) until the pipeline runs. Throws bfree::Error naming the file.
std::unique_ptr<Document> load_document(const std::string& mesh_path, const std::string& cut_path);
// Replaces the cut by a file's (edge list or CGAL selection). Throws, leaving the cut as it was.
void load_cut(Document& doc, const std::string& path);
// Writes the cut as an edge list. Throws IoError.
void save_cut(const Document& doc, const std::string& path);
// Replaces the cut by bfree::auto_cut's (landmarks 0: chosen from the shape; cut_holes: every
// hole joined to the outer loop too); returns how it cut.
std::string auto_cut(Document& doc, int landmarks, bool cut_holes);
// holes_fold_text() of the results on screen, where they were computed with the current cut
// (whose loops it counts). Empty otherwise.
std::string free_holes_folds(const Document& doc);
// holes_cut_fold_text() of them, where the current cut joined every hole of the mesh as read.
std::string cut_holes_folds(const Document& doc);
// The cut makes an annulus and the holes are free: its map collapses, and the run refuses it.
bool annulus_collapses(const Document& doc);
// Then: the check's message and what to change ("...: Pipeline's holes: fill, or a path ...").
std::string annulus_advice(const Document& doc);
// Whether Auto cut can leave two holes or more free, so that it offers to join them.
bool holes_can_stay_free(const Document& doc);
// Forgets the cut taken from the file's texture seams (--no-cut), as if it had none.
void drop_file_seams(Document& doc);
// After any change of doc.cut: topology check and seam colours.
void cut_changed(Document& doc);

// A job that cuts the mesh along the current cut and runs every stage.
PipelineJob rebuild_job(const Document& doc);
// A job that continues the current pipeline (step or run), or a rebuild when there is none.
PipelineJob continue_job(Document& doc, PipelineJob::Mode mode);
// Takes a finished job's results onto the screen; returns the message for the log.
std::string adopt_outcome(Document& doc, PipelineOutcome outcome);
// What changed since `stage`'s result on screen was computed, when a run has not caught up yet:
// "the cut", "the options", "the cut and the options", else empty. Options count only where
// they feed that stage (first_stage_changed): turning the repair on leaves the paper's stages
// current. Outdated results are shown marked so, and not exported.
std::string outdated(const Document& doc, Stage stage);
// The same for the first stage it is non-empty for (empty when every stage is current).
std::string outdated(const Document& doc);
// The first stage outdated(doc, stage) is non-empty for; kNumStages when none.
int first_outdated(const Document& doc);
// Whether the last run failed on the cut and options as they are now: Run would fail again.
bool refused_as_is(const Document& doc);
// After a cut edit that leads back to the cut on screen (Undo after Clear, say): marks the results
// current again and returns true, so nothing needs to re-run.
bool cut_matches_results(Document& doc);
// A stage's state as the stage list and the table say it: "outdated" (done, but what it
// depends on changed), "to run" (skipped last run, asked for now), else its state's name.
const char* stage_state_text(const Document& doc, Stage stage);
// Why `stage`'s map cannot be exported now, as the sidebar shows it and the log says it ("not
// exported: ..."); empty when it can: the file's own map, an outdated result or a stage not done.
std::string export_refusal(const Document& doc, Stage stage);
// A cut drawn or edited since it was loaded or saved: opening another mesh asks first.
bool unsaved_cut(const Document& doc);
// All stages stale (Reset).
void reset_stages(Document& doc);
// The map an export takes by default, as the CLI's -o does: the last stage the options on
// screen run (the repaired map once the repair is on; exported once it is computed).
Stage final_stage(const Document& doc);

// "0.06 ms", "68.1 ms", "1.02 s": 3 significant digits (fast stages had read "0.000 s").
std::string duration_text(double seconds);

// The sidebar's line about the last run: "last run 0.42 s: 4 stages computed", "... cancelled", ...
std::string last_run_text(const Document& doc);

}  // namespace bfree::viewer
