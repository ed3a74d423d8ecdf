#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/table.h"
#include "app/io/mesh_loader.h"
#include "app/io/report.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"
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
    const DistortionSummary s = distortion_summary(file.mesh.V, file.mesh.F, file.UV, file.FUV);
    if (args.has("--json")) {
        std::cout << to_json(s).dump(2) << "\n";
        return kExitOk;
    }
    const nlohmann::json j = to_json(s);
    std::vector<std::vector<std::string>> rows;
    for (const auto& [key, value] : j.items()) rows.push_back({key, value.dump()});
    std::cout << format_table({"metric", "value"}, rows);
    return kExitOk;
}

}  // namespace bfree::cli
