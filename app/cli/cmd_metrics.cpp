#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/table.h"
#include "app/io/json_text.h"
#include "app/io/mesh_loader.h"
#include "app/io/report.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/validate.h"
#include "core/metrics/distortion.h"

namespace bfree::cli {

int cmd_metrics(int argc, char** argv) {
    const Args args = parse_args(argc, argv, 2, {}, {"--json"});
    if (args.positional.size() != 1) throw UsageError("metrics takes one UVMESH.obj");
    const std::string& path = args.positional[0];
    const MeshFile file = load_mesh_file(path);  // glTF/GLB too: TEXCOORD_0 is measured
    if (file.FUV.rows() == 0) throw IoError(path + ": no texture coordinates (OBJ: every face needs f v/vt; glTF: TEXCOORD_0)");
    if (!file.mesh.V.allFinite()) throw IoError(path + ": NaN or infinite vertex coordinates");
    for (Eigen::Index t = 0; t < file.UV.rows(); ++t)  // a NaN vt had counted as one degenerate face
        if (!file.UV.row(t).allFinite())
            throw IoError(path + ": texture coordinate " + std::to_string(t + 1) + " is NaN or infinite");
    if (file.mesh.V.cwiseAbs().maxCoeff() > kMaxCoordinate)  // as param refuses them: their areas overflow
        throw IoError(path + ": vertex coordinates beyond 1e150; rescale the mesh");
    const DistortionSummary s = distortion_summary(file.mesh.V, file.mesh.F, file.UV, file.FUV);
    if (s.degenerate == s.faces)
        throw IoError(path + ": every face is degenerate in 3D or in UV; there is nothing to measure");
    if (args.has("--json")) {
        std::cout << json_text(to_json(s), 2) << "\n";
        return kExitOk;
    }
    const nlohmann::json j = to_json(s);
    std::vector<std::vector<std::string>> rows;
    for (const auto& [key, value] : j.items()) rows.push_back({key, json_text(value)});
    std::cout << format_table({"metric", "value"}, rows);
    return kExitOk;
}

}  // namespace bfree::cli
