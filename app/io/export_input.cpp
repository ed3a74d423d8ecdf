#include "app/io/export_input.h"

#include <Eigen/Geometry>  // cross()
#include <algorithm>
#include <cmath>

#include "app/io/report.h"
#include "core/error.h"

namespace bfree {

void check_export_options(const ExportOptions& o) {
    if (o.texture_size < 8 || o.texture_size > 8192)
        throw InvalidInputError("export: texture size must be 8..8192 pixels, got " + std::to_string(o.texture_size));
    if (o.checkers < 1 || o.checkers > o.texture_size)
        throw InvalidInputError("export: checkers must be 1.." + std::to_string(o.texture_size) + ", got " +
                                std::to_string(o.checkers));
}

static StageMap stage_map(const StageRecord& rec, Stage s, int num_vertices) {
    // Rows beyond the cut mesh's vertices would be hole-filling vertices; the pipeline already
    // drops them, the guard keeps the exporters' indexing safe regardless.
    return {stage_name(s),
            RowMatrix2d(rec.result.UV.topRows(std::min<Eigen::Index>(num_vertices, rec.result.UV.rows()))),
            rec.result.metrics};
}

ExportInput export_input(const Mesh& original, const CutMesh& disk, const std::array<StageRecord, kNumStages>& records,
                         Stage primary, const nlohmann::json& options, const std::string& source) {
    const StageRecord& rec = records[int(primary)];
    if (rec.state == StageState::Failed)
        throw SolverError(std::string("export: stage ") + stage_name(primary) + " failed: " + rec.error);
    if (rec.state != StageState::Done)
        throw InvalidInputError(std::string("export: stage ") + stage_name(primary) + " is not computed (" +
                                state_name(rec.state) + ")");
    const int nv = disk.mesh.num_vertices();
    if (rec.result.UV.rows() < nv || int(disk.to_original.size()) != nv)
        throw InvalidInputError(std::string("export: stage ") + stage_name(primary) +
                                " was computed on another mesh than the cut mesh given");
    ExportInput in{original, disk, {}, options, source};
    in.maps.push_back(stage_map(rec, primary, nv));
    for (int k = 0; k < kNumStages; ++k)
        if (Stage(k) != primary && records[k].state == StageState::Done && records[k].result.UV.rows() >= nv)
            in.maps.push_back(stage_map(records[k], Stage(k), nv));
    return in;
}

ExportInput export_input(const Mesh& original, const CutMesh& disk, const Pipeline& pipeline, Stage primary,
                         const nlohmann::json& options, const std::string& source) {
    std::array<StageRecord, kNumStages> records;
    for (int k = 0; k < kNumStages; ++k) records[k] = pipeline.record(Stage(k));
    return export_input(original, disk, records, primary, options, source);
}

UvFrame unit_frame(const RowMatrix2d& UV) {
    UvFrame frame;
    if (UV.rows() == 0) return frame;
    frame.offset = UV.colwise().minCoeff();
    const double side = (UV.colwise().maxCoeff() - frame.offset).maxCoeff();
    frame.scale = side > 0 && std::isfinite(side) ? 1.0 / side : 1.0;
    return frame;
}

RowMatrix2d to_unit(const RowMatrix2d& UV, const UvFrame& frame) {
    // Clamped so that float rounding cannot push a coordinate a hair outside [0,1].
    return ((UV.rowwise() - frame.offset) * frame.scale).cwiseMax(0.0).cwiseMin(1.0);
}

RowMatrix3d vertex_normals(const Mesh& mesh) {
    RowMatrix3d N = RowMatrix3d::Zero(mesh.num_vertices(), 3);
    for (int f = 0; f < mesh.num_faces(); ++f) {
        const Eigen::RowVector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                                 c = mesh.V.row(mesh.F(f, 2));
        const Eigen::RowVector3d n = (b - a).cross(c - a);  // length = twice the area: area weighting
        for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += n;
    }
    for (int v = 0; v < N.rows(); ++v) {
        const double len = N.row(v).norm();
        if (len > 0 && std::isfinite(len))
            N.row(v) /= len;
        else
            N.row(v) << 0, 0, 1;
    }
    return N;
}

FaceDistortion map_distortion(const ExportInput& in, size_t k) {
    return face_distortion(in.disk.mesh.V, in.disk.mesh.F, in.maps.at(k).UV, in.disk.mesh.F);
}

nlohmann::json export_metadata(const ExportInput& in, const ExportOptions& o) {
    nlohmann::json maps = nlohmann::json::array();
    for (const StageMap& m : in.maps) {
        const UvFrame frame = unit_frame(m.UV);
        maps.push_back({{"stage", m.name},
                        {"uv_scale", frame.scale},
                        {"uv_offset", {frame.offset[0], frame.offset[1]}},
                        {"metrics", to_json(m.metrics)}});
    }
    return {
        {"source", in.source},
        {"stage", in.maps.empty() ? "" : in.maps[0].name},
        {"uv_normalization",
         "unit = (uv - uv_offset) * uv_scale, the map's own units uv = unit / uv_scale + uv_offset; glTF's TEXCOORD "
         "(s, t) = (unit.x, 1 - unit.y), its origin being the top left; an OBJ's vt are unit"},
        {"vertices", in.disk.mesh.num_vertices()},
        {"original_vertices", in.original.num_vertices()},
        {"faces", in.disk.mesh.num_faces()},
        {"options", in.options},
        {"export",
         {{"texture_size", o.texture_size},
          {"checkers", o.checkers},
          {"all_stages_uv", o.all_stages_uv},
          {"heatmap", heatmap_name(o.heatmap)}}},
        {"maps", maps}};
}

}  // namespace bfree
