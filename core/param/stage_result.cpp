#include "core/param/stage_result.h"

#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"

#include <utility>

namespace bfree {

namespace {

StageDiagnostics diagnose_with(const Mesh& mesh, const RowMatrix2d& UV, std::vector<std::pair<int, int>> crossings,
                               DistortionSummary* summary) {
    const FaceDistortion fd = face_distortion(mesh.V, mesh.F, UV, mesh.F);
    if (summary) *summary = summarize(fd, static_cast<int>(crossings.size()));
    return diagnose(fd, std::move(crossings));
}

}  // namespace

StageDiagnostics diagnose(const FaceDistortion& fd, std::vector<std::pair<int, int>> crossings) {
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
    return diagnose_with(mesh, UV, boundary_self_intersections(mesh.F, UV), summary);
}

StageDiagnostics diagnose(const Mesh& mesh, const Boundary& boundary, const RowMatrix2d& UV,
                          DistortionSummary* summary) {
    return diagnose_with(mesh, UV, boundary_self_intersections(boundary.loops, boundary.faces, UV), summary);
}

}  // namespace bfree
