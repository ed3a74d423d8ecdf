#pragma once
// What every exporter (glTF, GLB, OBJ+MTL, layout picture, face CSV) takes: the mesh as read,
// the cut mesh the maps live on, and the maps with their metrics. Built from a Pipeline by the
// CLI and the viewer alike, so the two write the same files.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/io/heatmap.h"
#include "core/cut/cut_mesh.h"
#include "core/metrics/distortion.h"
#include "core/pipeline/pipeline.h"

namespace bfree {

struct StageMap {
    std::string name;           // stage_name(), e.g. "fixed-qh"
    RowMatrix2d UV;             // #V(disk) by 2, in the map's own units
    DistortionSummary metrics;  // METRICS.md summary of UV
};

struct ExportInput {
    Mesh original;               // the mesh as read: OBJ `v` lines keep its order
    CutMesh disk;                // vertices duplicated along seams only, to_original back; same faces
    std::vector<StageMap> maps;  // maps[0] is the exported map (TEXCOORD_0); the rest other stages
    nlohmann::json options;      // recorded as-is in the files' metadata
    std::string source;          // the input file, for metadata
};

struct ExportOptions {
    int texture_size = 1024;          // checker PNG (and layout picture) width = height in pixels
    int checkers = 16;                // squares along each side of the checker
    bool all_stages_uv = false;       // glTF: one TEXCOORD_n per map, not just maps[0]
    Heatmap heatmap = Heatmap::None;  // baked as COLOR_0 (glTF) / vertex colours (OBJ)
};

// Throws InvalidInputError naming the bad value (texture size 8..8192, 1 <= checkers <= size).
void check_export_options(const ExportOptions& options);

// The maps of `pipeline` (run on disk.mesh): `primary` first, then every other Done stage in
// pipeline order. Throws InvalidInputError when primary has not been computed and SolverError
// with the stage's message when it failed; stages other than primary that are not Done are left
// out.
ExportInput export_input(const Mesh& original, const CutMesh& disk, const Pipeline& pipeline, Stage primary,
                         const nlohmann::json& options, const std::string& source);
// Same from stage records kept apart from their Pipeline (the viewer copies them out of its
// background job): records[k] is stage k's.
ExportInput export_input(const Mesh& original, const CutMesh& disk, const std::array<StageRecord, kNumStages>& records,
                         Stage primary, const nlohmann::json& options, const std::string& source);

// A map moved into [0,1]^2 with its aspect ratio kept: unit = (uv - offset) * scale.
struct UvFrame {
    Eigen::RowVector2d offset = Eigen::RowVector2d::Zero();  // lower-left corner of the bounding box
    double scale = 1.0;                                      // 1 / longer side of the box
};
UvFrame unit_frame(const RowMatrix2d& UV);
RowMatrix2d to_unit(const RowMatrix2d& UV, const UvFrame& frame);

// #V by 3 unit vertex normals (3D-area-weighted face normals; +z for vertices in no face).
RowMatrix3d vertex_normals(const Mesh& mesh);

// Per-face distortion of map `k` on the cut mesh.
FaceDistortion map_distortion(const ExportInput& input, size_t k);

// Metadata shared by all formats: source, exported stage, options, per-map metrics and frames.
nlohmann::json export_metadata(const ExportInput& input, const ExportOptions& options);

}  // namespace bfree
