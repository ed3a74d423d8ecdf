#include "core/param/stage_result.h"

#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"

#include <utility>

namespace bfree {

StageDiagnostics diagnose(const FaceDistortion& fd, std::vector<std::pair<int, int>> crossings,
                          DistortionSummary* summary) {
    if (summary) *summary = summarize(fd, static_cast<int>(crossings.size()));
    StageDiagnostics d;
    for (int f = 0; f < int(fd.flipped.size()); ++f) {
        if (fd.flipped[f]) d.flipped_faces.push_back(f);
        if (fd.degenerate[f]) d.degenerate_faces.push_back(f);
    }
    d.boundary_crossings = std::move(crossings);
    if (fd.majority_sign < 0) d.notes.push_back("map is mirrored (clockwise majority orientation)");
    return d;
}

StageDiagnostics diagnose(const Mesh& mesh, const RowMatrix2d& UV, DistortionSummary* summary) {
    return diagnose(face_distortion(mesh.V, mesh.F, UV, mesh.F), boundary_self_intersections(mesh.F, UV), summary);
}

StageDiagnostics diagnose(const Mesh& mesh, const Boundary& boundary, const RowMatrix2d& UV,
                          DistortionSummary* summary) {
    return diagnose(face_distortion(mesh.V, mesh.F, UV, mesh.F),
                    boundary_self_intersections(boundary.loops, boundary.faces, UV), summary);
}

}  // namespace bfree
