#pragma once
// Helpers shared by the export/import tests: a finished pipeline on a real mesh, the Khronos
// validator, and an independent reader (tinygltf) for files bfree wrote.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tiny_gltf.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/io/export_input.h"
#include "core/cut/cut_io.h"
#include "core/mesh/mesh_io.h"
#include "tests/test_util.h"

namespace bfree::test {

// hand.off cut by hand.cut (1197 vertices), every stage run; maps[0] = `primary`.
inline ExportInput hand_export_input(Stage primary = Stage::FixedQH) {
    const MeshFile file = read_mesh(data_path("hand.off"));
    const CutFile cut = read_cut_file(data_path("hand.cut"), file.mesh.num_vertices());
    const CutMesh disk = cut_along_edges(file.mesh, cut.edges);
    Pipeline pipeline(disk.mesh);
    EXPECT_TRUE(pipeline.run_all());
    return export_input(file.mesh, disk, pipeline, primary, {{"test", true}}, "hand.off");
}

struct ValidatorResult {
    int code;
    std::string out;  // "errors=N warnings=N infos=N hints=N" and every error and warning
};

// The npm gltf-validator through node. Missing node or validator is a failure, not a skip:
// the README's test command installs both.
inline ValidatorResult run_validator(const std::string& path) {
    const std::string log = path + ".validator.txt";
    const std::string cmd = "node " + std::string(BFREE_SOURCE_DIR) + "/tests/gltf_validator/validate.js '" + path +
                            "' >'" + log + "' 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string out = read_text(log);
    std::remove(log.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline void expect_valid_gltf(const std::string& path) {
    const ValidatorResult r = run_validator(path);
    EXPECT_EQ(r.code, 0) << path << ": " << r.out
                         << (r.code == 127 || r.out.find("not installed") != std::string::npos
                                 ? " (install node and the validator: ./.ci/install-deps)"
                                 : "");
    EXPECT_NE(r.out.find("errors=0 warnings=0"), std::string::npos) << path << ": " << r.out;
}

// tinygltf's reading of `path` (.glb or .gltf), images decoded with stb.
inline tinygltf::Model load_gltf_model(const std::string& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool glb = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
    const bool ok = glb ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                        : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    EXPECT_TRUE(ok) << path << ": " << err;
    return model;
}

// Float accessor as rows of doubles (tightly packed, as bfree writes them).
inline Eigen::MatrixXd float_accessor(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors.at(index);
    const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
    const int comps = tinygltf::GetNumComponentsInType(a.type);
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    const float* p = reinterpret_cast<const float*>(m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset);
    Eigen::MatrixXd out(a.count, comps);
    for (size_t i = 0; i < a.count; ++i)
        for (int c = 0; c < comps; ++c) out(i, c) = p[i * comps + c];
    return out;
}

}  // namespace bfree::test
