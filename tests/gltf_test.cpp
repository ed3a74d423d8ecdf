// glTF/GLB export: every file passes the Khronos validator with zero errors and zero warnings,
// reads back (with tinygltf, independently of bfree's importer and through it) to exactly what
// was written, and carries a checker texture that decodes with stb.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/io/checker_texture.h"
#include "app/io/gltf_export.h"
#include "app/io/gltf_import.h"
#include "core/error.h"
#include "core/mesh/shapes.h"
#include "core/mesh/validate.h"
#include "tests/export_test_util.h"

using namespace bfree;
using namespace bfree::test;
namespace fs = std::filesystem;

namespace {

// The map fitted into the unit square, worked out here rather than with the exporter's own
// unit_frame(): moved to the origin and scaled uniformly until its longer side is 1.
RowMatrix2d unit_square(const RowMatrix2d& UV) {
    const Eigen::RowVector2d lo = UV.colwise().minCoeff(), hi = UV.colwise().maxCoeff();
    return (UV.rowwise() - lo) / (hi - lo).maxCoeff();
}

// Written TEXCOORD_n of map k: the unit-square map with glTF's t = 1 - v.
RowMatrix2d expected_texcoords(const ExportInput& in, size_t k) {
    RowMatrix2d unit = unit_square(in.maps[k].UV);
    unit.col(1) = (1.0 - unit.col(1).array()).matrix();
    return unit;
}

void expect_checker(const std::vector<unsigned char>& png, int size, int checkers) {
    int w = 0, h = 0, comp = 0;
    unsigned char* pixels = stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &comp, 3);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, size);
    EXPECT_EQ(h, size);
    const double cell = double(size) / checkers;
    for (int i = 0; i < checkers; ++i)
        for (int j = 0; j < checkers; ++j) {
            const int x = int((j + 0.5) * cell), y = int((i + 0.5) * cell);
            const Eigen::Vector3d expect = (i + j) % 2 == 0 ? kCheckerLight : kCheckerDark;
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(pixels[(size_t(y) * w + x) * 3 + c] / 255.0, expect[c], 0.5 / 255.0 + 1e-9)
                    << i << "," << j;
        }
    stbi_image_free(pixels);
}

// The image a glTF model's material points at, as stored (embedded view or decoded file).
std::vector<unsigned char> base_color_png(const tinygltf::Model& m, const std::string& dir) {
    const int tex = m.materials.at(0).pbrMetallicRoughness.baseColorTexture.index;
    const tinygltf::Image& img = m.images.at(m.textures.at(tex).source);
    if (img.bufferView >= 0) {
        const tinygltf::BufferView& v = m.bufferViews.at(img.bufferView);
        const auto& data = m.buffers.at(v.buffer).data;
        return {data.begin() + v.byteOffset, data.begin() + v.byteOffset + v.byteLength};
    }
    const std::string text = read_text(dir + "/" + img.uri);
    return {text.begin(), text.end()};
}

// Positions, indices and every TEXCOORD_n as written, through tinygltf.
void expect_round_trip(const std::string& path, const ExportInput& in, size_t maps) {
    const tinygltf::Model m = load_gltf_model(path);
    ASSERT_EQ(m.meshes.size(), 1u);
    ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
    const tinygltf::Primitive& prim = m.meshes[0].primitives[0];
    const Eigen::MatrixXd P = float_accessor(m, prim.attributes.at("POSITION"));
    ASSERT_EQ(P.rows(), in.disk.mesh.num_vertices());
    EXPECT_LE((P - in.disk.mesh.V).cwiseAbs().maxCoeff(), 1e-6);
    const tinygltf::Accessor& ia = m.accessors.at(prim.indices);
    ASSERT_EQ(ia.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    ASSERT_EQ(ia.count, size_t(in.disk.mesh.num_faces()) * 3);
    const tinygltf::BufferView& iv = m.bufferViews.at(ia.bufferView);
    const uint32_t* idx = reinterpret_cast<const uint32_t*>(m.buffers.at(iv.buffer).data.data() + iv.byteOffset);
    for (int f = 0; f < in.disk.mesh.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) ASSERT_EQ(int(idx[f * 3 + k]), in.disk.mesh.F(f, k));
    for (size_t k = 0; k < maps; ++k) {
        const Eigen::MatrixXd T = float_accessor(m, prim.attributes.at("TEXCOORD_" + std::to_string(k)));
        EXPECT_LE((T - expected_texcoords(in, k)).cwiseAbs().maxCoeff(), 1e-6) << k;
        EXPECT_GE(T.minCoeff(), 0.0);
        EXPECT_LE(T.maxCoeff(), 1.0);
    }
    EXPECT_EQ(prim.attributes.count("TEXCOORD_" + std::to_string(maps)), 0u);
    const Eigen::MatrixXd N = float_accessor(m, prim.attributes.at("NORMAL"));
    EXPECT_LE((N.rowwise().norm().array() - 1.0).abs().maxCoeff(), 1e-6);
}

}  // namespace

TEST(GltfExport, EveryVariantPassesTheValidatorAndRoundTrips) {
    const std::string d = temp_dir();
    const ExportInput in = hand_export_input();
    ASSERT_EQ(in.maps.size(), 4u);
    struct Variant {
        std::string name;
        ExportOptions options;
    };
    std::vector<Variant> variants = {{"plain", {}}, {"all", {}}, {"qc", {}}, {"area", {}}, {"small", {}}};
    variants[1].options.all_stages_uv = true;
    variants[2].options.heatmap = Heatmap::Qc;
    variants[3].options.heatmap = Heatmap::Area;
    variants[3].options.all_stages_uv = true;
    variants[4].options.texture_size = 64;
    variants[4].options.checkers = 5;
    for (const Variant& v : variants)
        for (const char* ext : {".glb", ".gltf"}) {
            SCOPED_TRACE(v.name + ext);
            const std::string path = d + "/" + v.name + ext;
            export_gltf(in, v.options, path);
            expect_valid_gltf(path);
            expect_round_trip(path, in, v.options.all_stages_uv ? in.maps.size() : 1);
            expect_checker(base_color_png(load_gltf_model(path), d), v.options.texture_size, v.options.checkers);
        }
    // Nothing but the requested files: no temporaries left behind.
    for (const auto& e : fs::directory_iterator(d))
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(GltfExport, ExtrasRecordScaleStagesMetricsAndHeatmap) {
    const std::string d = temp_dir();
    const ExportInput in = hand_export_input(Stage::FreeQH);
    ExportOptions o;
    o.all_stages_uv = true;
    o.heatmap = Heatmap::Qc;
    export_gltf(in, o, d + "/x.gltf");
    const auto doc = nlohmann::json::parse(read_text(d + "/x.gltf"));
    const auto& bfree = doc["asset"]["extras"]["bfree"];
    EXPECT_EQ(bfree["stage"], "free-qh");
    EXPECT_EQ(bfree["texcoords"]["TEXCOORD_0"], "free-qh");
    EXPECT_EQ(bfree["texcoords"]["TEXCOORD_1"], "circle");
    EXPECT_EQ(bfree["texcoords"]["TEXCOORD_3"], "fixed-qh");
    EXPECT_EQ(doc["meshes"][0]["extras"]["texcoords"], bfree["texcoords"]);
    const RowMatrix2d& uv = in.maps[0].UV;
    EXPECT_NEAR(bfree["maps"][0]["uv_scale"].get<double>() * (uv.colwise().maxCoeff() - uv.colwise().minCoeff()).maxCoeff(),
                1.0, 1e-12);
    EXPECT_NEAR(bfree["maps"][0]["metrics"]["qc_mean"].get<double>(), in.maps[0].metrics.qc_mean, 1e-12);
    EXPECT_EQ(bfree["options"]["test"], true);
    EXPECT_EQ(bfree["heatmap"]["quantity"], "qc");
    EXPECT_DOUBLE_EQ(bfree["heatmap"]["range"][1].get<double>(), in.maps[0].metrics.qc_p95);
    // Seam duplication only: the cut mesh's vertices, more than the original's.
    EXPECT_EQ(bfree["vertices"], in.disk.mesh.num_vertices());
    EXPECT_GT(in.disk.mesh.num_vertices(), in.original.num_vertices());
    const tinygltf::Model m = load_gltf_model(d + "/x.gltf");
    const Eigen::MatrixXd C = float_accessor(m, m.meshes[0].primitives[0].attributes.at("COLOR_0"));
    EXPECT_EQ(C.rows(), in.disk.mesh.num_vertices());
    EXPECT_GE(C.minCoeff(), 0.0);
    EXPECT_LE(C.maxCoeff(), 1.0);
    EXPECT_GT((C.rowwise() - C.colwise().mean()).cwiseAbs().maxCoeff(), 0.05) << "heatmap is not constant";
}

TEST(GltfExport, OwnImporterReadsBackWhatWasWritten) {
    const std::string d = temp_dir();
    const ExportInput in = hand_export_input();
    for (const char* name : {"/h.glb", "/h.gltf"}) {
        export_gltf(in, {}, d + name);
        const GltfMesh g = read_gltf(d + name);
        ASSERT_EQ(g.V.rows(), in.disk.mesh.num_vertices());
        EXPECT_LE((g.V - in.disk.mesh.V).cwiseAbs().maxCoeff(), 1e-6);
        EXPECT_EQ(g.F, in.disk.mesh.F);
        // bfree's convention again (v up): the unit-square map itself.
        EXPECT_LE((g.UV - unit_square(in.maps[0].UV)).cwiseAbs().maxCoeff(), 1e-6);
        // Welded, it is the mesh as read (hand.off has no two vertices at one position).
        const MeshFile mf = read_gltf_mesh(d + name);
        EXPECT_EQ(mf.mesh.num_vertices(), in.original.num_vertices());
        EXPECT_EQ(mf.notes, std::vector<std::string>{"welded " + std::to_string(in.disk.mesh.num_vertices()) +
                                                     " glTF vertices by bfree's vertex ids (_BFREE_VERTEX) into " +
                                                     std::to_string(in.original.num_vertices())});
        EXPECT_EQ(mf.FUV, in.disk.mesh.F);
        const DistortionSummary s = distortion_summary(mf.mesh.V, mf.mesh.F, mf.UV, mf.FUV);
        EXPECT_NEAR(s.qc_mean, in.maps[0].metrics.qc_mean, 1e-5);
        EXPECT_EQ(s.flipped, in.maps[0].metrics.flipped);
    }
}

// A mesh far from the origin is stored about its centre, the node's translation moving it back:
// the hand moved 1e6 of its sizes away reads back at its place, its map's distortion as it was
// (stored at their place, floats kept 7 digits of 1e6 and the faces had come back distorted).
TEST(GltfExport, FarFromTheOriginKeepsItsShape) {
    ExportInput in = hand_export_input();
    const double size = (in.disk.mesh.V.colwise().maxCoeff() - in.disk.mesh.V.colwise().minCoeff()).maxCoeff();
    const Eigen::RowVector3d far(1e6 * size, -3e5 * size, 2e6 * size);
    in.disk.mesh.V.rowwise() += far;
    in.original.V.rowwise() += far;
    const std::string path = temp_dir() + "/far.glb";
    export_gltf(in, {}, path);
    expect_valid_gltf(path);
    const tinygltf::Model model = load_gltf_model(path);
    ASSERT_EQ(model.nodes[0].translation.size(), 3u);
    EXPECT_NEAR(model.nodes[0].translation[0], far.x(), 1e-3 * size * 1e6);
    const MeshFile back = read_gltf_mesh(path);
    ASSERT_EQ(back.mesh.num_vertices(), in.original.num_vertices());
    EXPECT_LE((back.mesh.V - in.original.V).cwiseAbs().maxCoeff(), 1e-6 * size);
    const DistortionSummary s = distortion_summary(back.mesh.V, back.mesh.F, back.UV, back.FUV);
    EXPECT_NEAR(s.qc_mean, in.maps[0].metrics.qc_mean, 1e-5);
    EXPECT_NEAR(s.area_log_abs_mean, in.maps[0].metrics.area_log_abs_mean, 1e-5);
}

// The export's _BFREE_VERTEX ids weld exactly the seam copies: a mesh whose own vertices coincide
// (here the hand already cut open, whose cut's two sides share positions; CGAL's
// elephant-with-holes has 65 such vertices) reads back as itself. Welded by position, its cut
// had closed again (and elephant-with-holes was refused, non-manifold).
TEST(GltfExport, CoincidentVerticesOfTheMeshStayApart) {
    const MeshFile file = read_mesh(data_path("hand.off"));
    const Mesh opened = cut_along_edges(file.mesh, read_cut_file(data_path("hand.cut"), file.mesh.num_vertices()).edges).mesh;
    const CutMesh disk = cut_along_edges(opened, EdgeList(0, 2));
    Pipeline pipeline(disk.mesh);
    ASSERT_TRUE(pipeline.run_all());
    const ExportInput in = export_input(opened, disk, pipeline, Stage::FixedQH, {}, "hand opened");
    const std::string path = temp_dir() + "/opened.glb";
    export_gltf(in, {}, path);
    expect_valid_gltf(path);
    const MeshFile back = read_gltf_mesh(path);
    EXPECT_EQ(back.mesh.F, opened.F);
    EXPECT_EQ(back.mesh.num_vertices(), opened.num_vertices());
    EXPECT_TRUE(inspect(back.mesh).is_disk()) << inspect(back.mesh).topology();
    EXPECT_EQ(inspect(back.mesh).boundary_loops.size(), 1u);
    EXPECT_TRUE(back.notes.empty()) << back.notes[0];  // nothing welded: the file has no seam
}

// A _BFREE_VERTEX that is not what bfree writes is someone else's: the seam copies are welded by
// position then, and the file still reads. Here in the hand's .gltf: pointed at TEXCOORD_0's
// VEC2 accessor, and (in its .bin) every id 0, which disagrees with the positions.
TEST(GltfImport, ForeignSourceVertexIdsFallBackToPositions) {
    const std::string d = temp_dir();
    const ExportInput in = hand_export_input();
    const std::string path = d + "/h.gltf";
    export_gltf(in, {}, path);
    nlohmann::json j = nlohmann::json::parse(read_text(path));
    nlohmann::json& attributes = j["meshes"][0]["primitives"][0]["attributes"];
    const int ids = attributes["_BFREE_VERTEX"];
    const std::string by_position = "welded " + std::to_string(in.disk.mesh.num_vertices()) +
                                    " glTF vertices at identical positions into " + std::to_string(in.original.num_vertices());
    auto read_with = [&](const nlohmann::json& doc) {
        write_text(path, doc.dump());
        return read_gltf_mesh(path);
    };
    nlohmann::json wrong_type = j;
    wrong_type["meshes"][0]["primitives"][0]["attributes"]["_BFREE_VERTEX"] = attributes["TEXCOORD_0"];
    MeshFile mf = read_with(wrong_type);
    EXPECT_EQ(mf.notes, std::vector<std::string>{by_position});
    EXPECT_EQ(mf.mesh.num_vertices(), in.original.num_vertices());
    // Every id 0 in the buffer: one id, many positions.
    const nlohmann::json& view = j["bufferViews"][j["accessors"][ids]["bufferView"].get<int>()];
    std::fstream bin(d + "/h.bin", std::ios::in | std::ios::out | std::ios::binary);
    bin.seekp(view.value("byteOffset", 0) + j["accessors"][ids].value("byteOffset", 0));
    const std::vector<char> zeros(size_t(in.disk.mesh.num_vertices()) * 4, 0);
    bin.write(zeros.data(), std::streamsize(zeros.size()));
    bin.close();
    mf = read_with(j);
    EXPECT_EQ(mf.notes, std::vector<std::string>{by_position});
    EXPECT_EQ(mf.mesh.F, in.original.F);
}

// A face squeezed to 1e-9 of the layout's size is a triangle in doubles and none in the file's
// 32-bit floats: the note says so, with the file's count, which reading the file back confirms.
// Face 0's corners a, b are put on a grid that floats hold exactly, c a hair off their midpoint.
TEST(GltfExport, PrecisionNoteNamesWhatFloatsLose) {
    ExportInput in = hand_export_input();
    EXPECT_EQ(gltf_precision_note(in), "");  // an ordinary map loses nothing
    RowMatrix2d& UV = in.maps[0].UV;
    const UvFrame frame = unit_frame(UV);
    auto to_uv = [&](const Eigen::RowVector2d& unit) -> Eigen::RowVector2d { return unit / frame.scale + frame.offset; };
    int f = 0;  // a face off the frame's edge, so that the frame stays
    for (; f < in.disk.mesh.num_faces(); ++f) {
        bool inside = true;
        for (int c = 0; c < 3; ++c) {
            const Eigen::RowVector2d u = (UV.row(in.disk.mesh.F(f, c)) - frame.offset) * frame.scale;
            inside = inside && u.minCoeff() > 0.05 && u.maxCoeff() < 0.95;
        }
        if (inside) break;
    }
    ASSERT_LT(f, in.disk.mesh.num_faces());
    const Eigen::RowVector3i t = in.disk.mesh.F.row(f);
    auto grid = [&](int v) {
        const Eigen::RowVector2d u = (UV.row(v) - frame.offset) * frame.scale;
        return Eigen::RowVector2d(std::round(u.x() * 1024) / 1024, std::round(u.y() * 1024) / 1024);
    };
    const Eigen::RowVector2d a = grid(t[0]), b = grid(t[1]), c = (UV.row(t[2]) - frame.offset) * frame.scale;
    ASSERT_GT((b - a).norm(), 0.0);
    const Eigen::RowVector2d normal = Eigen::RowVector2d(-(b - a).y(), (b - a).x()).normalized();
    const double side = (c - a).dot(normal) > 0 ? 1.0 : -1.0;
    UV.row(t[0]) = to_uv(a);
    UV.row(t[1]) = to_uv(b);
    UV.row(t[2]) = to_uv(0.5 * (a + b) + side * 1e-9 * normal);
    const DistortionSummary map = distortion_summary(in.disk.mesh.V, in.disk.mesh.F, UV, in.disk.mesh.F);
    EXPECT_EQ(map.degenerate, 0);
    in.maps[0].metrics = map;  // as export_input would have measured this map
    const std::string note = gltf_precision_note(in);
    ASSERT_NE(note, "");
    const std::string d = temp_dir();
    export_gltf(in, {}, d + "/squeezed.glb");
    const MeshFile back = read_gltf_mesh(d + "/squeezed.glb");
    const DistortionSummary file = distortion_summary(back.mesh.V, back.mesh.F, back.UV, back.FUV);
    EXPECT_GE(file.degenerate, 1);
    EXPECT_NE(note.find(std::to_string(file.degenerate) + " degenerate"), std::string::npos) << note;
}

TEST(GltfExport, ClosedMeshWithAutoCutExportsValidFiles) {
    const std::string d = temp_dir();
    write_obj(d + "/ball.obj", icosphere(2));
    const CliResult r =
        run_cli("param " + d + "/ball.obj --auto-cut -o " + d + "/ball.glb --bake-heatmap area --all-stages-uv");
    ASSERT_EQ(r.code, 0) << r.err;
    expect_valid_gltf(d + "/ball.glb");
    ASSERT_EQ(run_cli("param " + d + "/ball.obj --auto-cut -o " + d + "/ball.gltf").code, 0);
    expect_valid_gltf(d + "/ball.gltf");
    const GltfMesh g = read_gltf(d + "/ball.glb");
    EXPECT_GT(g.V.rows(), icosphere(2).V.rows());  // the seam's vertices twice
    EXPECT_EQ(g.F.rows(), icosphere(2).F.rows());
}

TEST(GltfExport, DefaultMeshExportsAreValid) {
    const std::string d = temp_dir();
    const std::string bunny = asset_path("bunny.off") + " --cut " + asset_path("bunny.cut");
    for (const char* name : {"/bunny.glb", "/bunny.gltf"}) {
        const CliResult r = run_cli("param " + bunny + " -o " + d + name);
        ASSERT_EQ(r.code, 0) << r.err;
        expect_valid_gltf(d + name);
    }
    EXPECT_TRUE(fs::exists(d + "/bunny.bin"));
    EXPECT_TRUE(fs::exists(d + "/bunny.png"));
}

TEST(GltfExport, StageNotComputedOrBadOptionsThrowAndWriteNothing) {
    const std::string d = temp_dir();
    const Mesh m = disk(3, 12);
    const CutMesh cm = cut_along_edges(m, EdgeList(0, 2));
    Pipeline pipeline(cm.mesh);
    EXPECT_THROW(export_input(m, cm, pipeline, Stage::FreeQH, {}, "disk"), InvalidInputError);
    ASSERT_TRUE(pipeline.run_to(Stage::FreeConformal));
    EXPECT_THROW(export_input(m, cm, pipeline, Stage::FixedQH, {}, "disk"), InvalidInputError);
    const ExportInput in = export_input(m, cm, pipeline, Stage::FreeConformal, {}, "disk");
    EXPECT_EQ(in.maps.size(), 2u);  // only the computed stages
    ExportOptions bad;
    bad.checkers = 0;
    EXPECT_THROW(export_gltf(in, bad, d + "/x.glb"), InvalidInputError);
    bad = {};
    bad.texture_size = 100000;
    EXPECT_THROW(export_gltf(in, bad, d + "/x.gltf"), InvalidInputError);
    EXPECT_THROW(export_gltf(in, {}, d + "/x.fbx"), IoError);
    EXPECT_THROW(export_gltf(in, {}, d + "/missing/x.glb"), IoError);
    EXPECT_TRUE(fs::is_empty(d));
}

TEST(GltfExport, FailedStageIsRefusedWithItsMessage) {
    const Mesh m = disk(3, 12);
    const CutMesh cm = cut_along_edges(m, EdgeList(0, 2));
    Pipeline pipeline(cm.mesh);
    ASSERT_TRUE(pipeline.run_all());
    std::array<StageRecord, kNumStages> records;
    for (int k = 0; k < kNumStages; ++k) records[k] = pipeline.record(Stage(k));
    records[2].state = StageState::Failed;
    records[2].error = "factorization failed";
    try {
        export_input(m, cm, records, Stage::FreeQH, {}, "disk");
        FAIL() << "expected SolverError";
    } catch (const SolverError& e) {
        EXPECT_NE(std::string(e.what()).find("stage free-qh failed: factorization failed"), std::string::npos)
            << e.what();
    }
    // Another stage's failure only leaves that stage out.
    const ExportInput in = export_input(m, cm, records, Stage::FixedQH, {}, "disk");
    ASSERT_EQ(in.maps.size(), 3u);
    for (const StageMap& map : in.maps) EXPECT_NE(map.name, "free-qh");
}

TEST(GltfExport, MultiFileGltfIsAllOrNothing) {
    const std::string d = temp_dir();
    const ExportInput in = hand_export_input();
    fs::create_directories(d + "/x.png");  // the texture cannot be written
    try {
        export_gltf(in, {}, d + "/x.gltf");
        FAIL() << "expected IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(d + "/x.gltf"));
    EXPECT_FALSE(fs::exists(d + "/x.bin"));
    for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "x.png") << e.path();
}
