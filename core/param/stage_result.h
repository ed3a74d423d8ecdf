#pragma once
// What every stage function returns: the map, how its solve went, and what is wrong with it.
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/metrics/distortion.h"
#include "core/param/disk_geometry.h"
#include "core/solve/linear_solve.h"

namespace bfree {

struct StageDiagnostics {
    std::vector<int> flipped_faces;     // faces against the map's majority orientation
    std::vector<int> degenerate_faces;  // zero-area or non-finite UV triangles
    std::vector<std::pair<int, int>> boundary_crossings;  // faces owning crossing boundary edges
    std::vector<std::string> notes;     // non-fatal findings, human-readable
    // Where the stage fell short of its aim (a repair that left faults, or that made the other
    // faces worse): the CLI prints these and the viewer shows them, beside the map it still gives.
    std::vector<std::string> warnings;
};

// What a repair reports besides its map: the faults (flipped, degenerate, crossings) before and
// after, and the summary on the faces that were no fault in its input, before and after (their
// qc_mean and area_log_abs_mean: the 10% bar).
struct RepairOutcome {
    int faults_before = 0, faults_after = 0;
    DistortionSummary unflipped_before, unflipped_after;
};

struct StageResult {
    RowMatrix2d UV;  // #V by 2, in the map's own units (3D scale for stages 1-3)
    SolveInfo solve;
    StageDiagnostics diagnostics;
    DistortionSummary metrics;  // METRICS.md summary of UV on the stage's mesh
    double seconds = 0.0;       // whole stage, assembly and evaluation included
    std::optional<RepairOutcome> repair;  // the repaired stage's (repair_map), else none
};

// Flipped and degenerate faces and boundary crossings: what makes a map no valid layout (and
// what the repair removes).
inline int fault_count(const StageDiagnostics& d) {
    return int(d.flipped_faces.size() + d.degenerate_faces.size() + d.boundary_crossings.size());
}

// Flips, degenerate faces and boundary crossings of UV on mesh; `summary`, when given, receives
// the METRICS.md summary from the same per-face pass.
StageDiagnostics diagnose(const Mesh& mesh, const RowMatrix2d& UV, DistortionSummary* summary = nullptr);

// The same with the mesh's boundary loops already found (find_boundary), as the Pipeline's
// stages and the repair's rounds have them.
StageDiagnostics diagnose(const Mesh& mesh, const Boundary& boundary, const RowMatrix2d& UV,
                          DistortionSummary* summary = nullptr);
// The same from a per-face pass already made (face_distortion) and the crossings found.
StageDiagnostics diagnose(const FaceDistortion& fd, std::vector<std::pair<int, int>> crossings,
                          DistortionSummary* summary = nullptr);

inline StageDiagnostics diagnose(const DiskGeometry& disk, const RowMatrix2d& UV, DistortionSummary* summary = nullptr) {
    return diagnose(disk.mesh(), disk.boundary(), UV, summary);
}

}  // namespace bfree
