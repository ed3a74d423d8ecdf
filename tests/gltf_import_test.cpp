// glTF/GLB import: triangle primitives merged (with a note), TEXCOORD_0 kept so `bfree metrics`
// measures maps made elsewhere, node transforms applied; everything bfree cannot read is refused
// with one line naming the file and the problem.
#include "app/io/gltf_import.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/io/mesh_loader.h"
#include "core/error.h"
#include "tests/test_util.h"

using namespace bfree;
using namespace bfree::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Primitive {
    std::vector<float> pos;  // xyz per vertex
    std::vector<uint32_t> idx;
    std::vector<float> uv;  // st per vertex, empty = none
    int mode = 4;
};

// A unit square in the z = 0 plane, two triangles, texture coordinates = positions (t down).
Primitive square(float dx = 0) {
    return {{dx, 0, 0, dx + 1, 0, 0, dx + 1, 1, 0, dx, 1, 0}, {0, 1, 2, 0, 2, 3}, {0, 1, 1, 1, 1, 0, 0, 0}};
}

int add_accessor(json& doc, std::string& bin, const void* data, size_t bytes, int component, size_t count,
                 const char* type) {
    while (bin.size() % 4) bin.push_back('\0');
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
    bin.append(static_cast<const char*>(data), bytes);
    doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1},
                                {"componentType", component},
                                {"count", count},
                                {"type", type}});
    return int(doc["accessors"].size()) - 1;
}

// One mesh with `prims`, one node, one scene; the buffer in `bin` (uri set by the caller).
json make_doc(const std::vector<Primitive>& prims, std::string& bin) {
    json doc = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};
    json ps = json::array();
    for (const Primitive& p : prims) {
        json attrs = {
            {"POSITION", add_accessor(doc, bin, p.pos.data(), p.pos.size() * 4, 5126, p.pos.size() / 3, "VEC3")}};
        doc["accessors"].back()["min"] = {0, 0, 0};
        doc["accessors"].back()["max"] = {p.pos[3], 1, 0};
        if (!p.uv.empty())
            attrs["TEXCOORD_0"] = add_accessor(doc, bin, p.uv.data(), p.uv.size() * 4, 5126, p.uv.size() / 2, "VEC2");
        json prim = {{"attributes", attrs}, {"mode", p.mode}};
        if (!p.idx.empty())
            prim["indices"] = add_accessor(doc, bin, p.idx.data(), p.idx.size() * 4, 5125, p.idx.size(), "SCALAR");
        ps.push_back(prim);
    }
    doc["meshes"] = json::array({{{"primitives", ps}}});
    doc["nodes"] = json::array({{{"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", json::array({0})}}});
    doc["scene"] = 0;
    return doc;
}

// Writes DIR/name.gltf and DIR/name.bin; returns the .gltf path.
std::string write_gltf(const std::string& name, json doc, const std::string& bin) {
    const std::string dir = temp_dir();
    doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", name + ".bin"}}});
    write_text(dir + "/" + name + ".bin", bin);
    return write_text(dir + "/" + name + ".gltf", doc.dump(1));
}

std::string write_gltf(const std::string& name, const std::vector<Primitive>& prims) {
    std::string bin;
    return write_gltf(name, make_doc(prims, bin), bin);
}

// Runs `bfree info` and expects exit 2 with `message` on one line naming the file.
void expect_refused(const std::string& path, const std::string& message) {
    const CliResult r = run_cli("info " + path);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(path + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

TEST(GltfImport, ReadsTrianglesUvAndMergesPrimitivesWithANote) {
    const std::string path = write_gltf("two", {square(0), square(1)});
    const GltfMesh g = read_gltf(path);
    EXPECT_EQ(g.V.rows(), 8);
    EXPECT_EQ(g.F.rows(), 4);
    EXPECT_EQ(g.F.row(2), Eigen::RowVector3i(4, 5, 6));
    EXPECT_EQ(g.primitives, 2);
    ASSERT_EQ(g.UV.rows(), 8);
    EXPECT_DOUBLE_EQ(g.UV(2, 1), 1.0);  // glTF's t = 0 is the top row: v = 1 - t
    EXPECT_DOUBLE_EQ(g.UV(0, 1), 0.0);
    ASSERT_EQ(g.notes.size(), 1u);
    EXPECT_NE(g.notes[0].find("merged 2 triangle primitives"), std::string::npos);
    // Welded: the squares share an edge, 6 distinct positions.
    const MeshFile mf = load_mesh_file(path);
    EXPECT_EQ(mf.mesh.num_vertices(), 6);
    EXPECT_EQ(mf.FUV.rows(), 4);
    const CliResult info = run_cli("info " + path);
    EXPECT_EQ(info.code, 0) << info.err;
    EXPECT_NE(info.out.find("note: merged 2 triangle primitives into one mesh"), std::string::npos) << info.out;
    // The map is the identity on a flat square: conformal, no flips.
    const CliResult m = run_cli("metrics " + path + " --json");
    ASSERT_EQ(m.code, 0) << m.err;
    const auto j = json::parse(m.out);
    EXPECT_NEAR(j["qc_mean"].get<double>(), 1.0, 1e-9);
    EXPECT_EQ(j["flipped"], 0);
}

TEST(GltfImport, NodeTransformsStripsAndGlb) {
    std::string bin;
    Primitive strip = square();
    strip.idx = {0, 1, 3, 2};  // the same square as a strip
    strip.mode = 5;
    json doc = make_doc({strip}, bin);
    doc["nodes"][0]["scale"] = {2.0, 2.0, 2.0};
    doc["nodes"][0]["translation"] = {0.0, 0.0, 5.0};
    const GltfMesh g = read_gltf(write_gltf("strip", doc, bin));
    ASSERT_EQ(g.F.rows(), 2);
    EXPECT_EQ(g.F.row(0), Eigen::RowVector3i(0, 1, 3));
    EXPECT_EQ(g.F.row(1), Eigen::RowVector3i(3, 1, 2));  // odd strip triangles keep the winding
    EXPECT_DOUBLE_EQ(g.V(2, 0), 2.0);
    EXPECT_DOUBLE_EQ(g.V(2, 2), 5.0);
    // The same document as GLB.
    while (bin.size() % 4) bin.push_back('\0');
    doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string js = doc.dump();
    while (js.size() % 4) js.push_back(' ');
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = u32(0x46546C67) + u32(2) + u32(uint32_t(28 + js.size() + bin.size())) +
                            u32(uint32_t(js.size())) + u32(0x4E4F534A) + js + u32(uint32_t(bin.size())) +
                            u32(0x004E4942) + bin;
    const GltfMesh b = read_gltf(write_text(temp_dir() + "/strip.glb", glb));
    EXPECT_EQ(b.V, g.V);
    EXPECT_EQ(b.F, g.F);
    // glTF 1.0's binary (header version 1) lays its chunks out otherwise: not read as 2.0.
    expect_refused(write_text(temp_dir() + "/v1.glb", glb.substr(0, 4) + u32(1) + glb.substr(8)),
                   "GLB header version 1; bfree reads GLB version 2");
}

TEST(GltfImport, PointsAndLinesOnlyOrNoTrianglesAreRefused) {
    Primitive lines = square();
    lines.mode = 1;
    expect_refused(write_gltf("lines", {lines}), "only point or line primitives (1); bfree needs triangles");
    Primitive points = square();
    points.mode = 0;
    points.idx.clear();
    expect_refused(write_gltf("points", {points}), "only point or line primitives");
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["meshes"][0]["primitives"] = json::array();
    expect_refused(write_gltf("empty", doc, bin), "no triangles");
    // Lines beside triangles are ignored with a note.
    const GltfMesh g = read_gltf(write_gltf("mixed", {square(), lines}));
    EXPECT_EQ(g.F.rows(), 2);
    EXPECT_NE(g.notes.back().find("1 point/line primitives ignored"), std::string::npos);
}

TEST(GltfImport, SparseDracoAndMissingBuffersAreRefused) {
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["accessors"][0]["sparse"] = {
        {"count", 1}, {"indices", {{"bufferView", 2}, {"componentType", 5125}}}, {"values", {{"bufferView", 0}}}};
    expect_refused(write_gltf("sparse", doc, bin), "sparse accessors are not supported");

    bin.clear();
    doc = make_doc({square()}, bin);
    doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    doc["meshes"][0]["primitives"][0]["extensions"] = {
        {"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}};
    expect_refused(write_gltf("draco", doc, bin), "KHR_draco_mesh_compression) are not supported");

    const std::string path = write_gltf("nobin", {square()});
    fs::remove(temp_dir() + "/nobin.bin");
    expect_refused(path, "nobin.bin");

    expect_refused(write_text(temp_dir() + "/junk.glb", "glTF but not really"), "Too short data size for glTF Binary");
    expect_refused(write_text(temp_dir() + "/junk.gltf", "{ not json"), "parse error at line 1");
    expect_refused(temp_dir() + "/missing.glb", "cannot open file");
    Primitive bad = square();
    bad.idx = {0, 1, 7};
    expect_refused(write_gltf("badindex", {bad}), "index 7 out of range (4 vertices)");
}

// Accessors that would be read outside their buffer, or indices that are not integers: a NaN
// float index had crashed the reader, a byteOffset near 2^64 had read before the buffer.
TEST(GltfImport, HostileAccessorsAreRefused) {
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["accessors"][0]["byteOffset"] = 18446744073709551612ull;  // 2^64 - 4
    expect_refused(write_gltf("wrap", doc, bin), "accessor 0 (POSITION) reads past the end of its buffer");
    bin.clear();
    doc = make_doc({square()}, bin);
    doc["accessors"][0]["count"] = 4611686018427387905ull;  // 2^62 + 1
    expect_refused(write_gltf("count", doc, bin), "accessor 0 (POSITION) reads past the end of its buffer");
    bin.clear();
    doc = make_doc({square()}, bin);
    const float nan_indices[6] = {0, 1, 2, 0, 2, std::nanf("")};
    doc["meshes"][0]["primitives"][0]["indices"] = add_accessor(doc, bin, nan_indices, sizeof nan_indices, 5126, 6, "SCALAR");
    expect_refused(write_gltf("floatindex", doc, bin), "glTF requires indices to be SCALAR unsigned integers");
}

// Layouts the spec does not allow, each of which had read as something else: POSITION of bytes
// (as duplicate faces), VEC3 indices (as a buffer overrun), elements overlapping by their stride
// (as a mesh of shifted bytes), a scale of 0 (as duplicate faces), another glTF version.
TEST(GltfImport, LayoutsTheSpecForbidsAreRefused) {
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["accessors"][0]["componentType"] = 5121;
    expect_refused(write_gltf("ubyte", doc, bin), "glTF requires POSITION to be VEC3 of floats (5126)");
    doc = make_doc({square()}, bin = "");
    const int indices = doc["meshes"][0]["primitives"][0]["indices"];
    doc["accessors"][indices]["type"] = "VEC3";
    expect_refused(write_gltf("vec3idx", doc, bin), "glTF requires indices to be SCALAR unsigned integers");
    doc = make_doc({square()}, bin = "");
    doc["bufferViews"][int(doc["accessors"][0]["bufferView"])]["byteStride"] = 4;
    expect_refused(write_gltf("stride4", doc, bin), "byteStride 4, less than its 12-byte elements");
    doc = make_doc({square()}, bin = "");
    doc["nodes"][0]["scale"] = {0, 0, 0};
    expect_refused(write_gltf("scale0", doc, bin), "node transform is singular (a scale of 0?)");
    doc = make_doc({square()}, bin = "");
    doc["asset"]["version"] = "3.0";
    expect_refused(write_gltf("v3", doc, bin), "asset.version is '3.0'; bfree reads glTF 2.0");
}

// What a reader must not take as something else: an extension it does not know but the file
// requires, a scene that does not exist, a transform of the wrong length, a triangle list cut
// short. Each had loaded as if it were not there.
TEST(GltfImport, WhatTheFileRequiresOrMisstatesIsRefused) {
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["extensionsUsed"] = {"EXT_foo", "KHR_materials_unlit"};
    doc["extensionsRequired"] = {"EXT_foo"};
    expect_refused(write_gltf("required", doc, bin), "requires the extension EXT_foo, which bfree cannot read");
    for (const char* looks : {"KHR_materials_unlit", "EXT_texture_webp", "KHR_texture_basisu"}) {  // images, materials
        doc["extensionsRequired"] = {looks};
        EXPECT_EQ(read_gltf(write_gltf("looks", doc, bin)).F.rows(), 2) << looks;
    }
    doc["extensionsUsed"] = doc["extensionsRequired"] = {"KHR_texture_transform"};
    const GltfMesh transformed = read_gltf(write_gltf("transform", doc, bin));
    EXPECT_EQ(transformed.notes.back(), "KHR_texture_transform ignored: TEXCOORD_0 is measured as stored");
    bin.clear();
    doc = make_doc({square()}, bin);
    doc["scene"] = 9;
    expect_refused(write_gltf("scene9", doc, bin), "scene 9 does not exist (1 scenes)");
    bin.clear();
    doc = make_doc({square()}, bin);
    doc["nodes"][0]["matrix"] = {2, 0, 0};
    expect_refused(write_gltf("matrix3", doc, bin), "node 0 has a matrix, translation, rotation or scale of the wrong length");
    Primitive cut_short = square();
    cut_short.idx = {0, 1, 2, 0, 2};
    expect_refused(write_gltf("idx5", {cut_short}), "a triangle list of 5 indices (not a multiple of 3: truncated?)");
}

// NaN compares with nothing, so the weld had merged 299 vertices into 1 and counted 1 bad one.
TEST(GltfImport, NanPositionsAreCountedNotWelded) {
    Primitive p = square();
    p.pos[3] = p.pos[6] = std::nanf("");
    const MeshFile m = read_gltf_mesh(write_gltf("nanpos", {p}));
    EXPECT_EQ(m.mesh.num_vertices(), 4);
    int finite = 0;
    for (int v = 0; v < m.mesh.num_vertices(); ++v) finite += m.mesh.V.row(v).allFinite();
    EXPECT_EQ(finite, 2);
}

TEST(GltfImport, UnknownExtensionsListGltf) {
    const CliResult r = run_cli("info " + write_text(temp_dir() + "/mesh.fbx", "x"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("(expected .obj, .off, .ply, .stl, .gltf or .glb)"), std::string::npos) << r.err;
}

// Nodes: a chain of 100 (translations adding up) loads; a node reached twice, through a loop
// or a second parent, is refused as that (a depth limit of 64 had called a chain of 66 a loop).
// JSON nested 20,000 levels deep had overflowed tinygltf's recursive parser (SIGSEGV).
TEST(GltfImport, NodeTreesAndDeepJson) {
    std::string bin;
    json doc = make_doc({square()}, bin);
    doc["nodes"] = json::array();
    for (int k = 0; k < 100; ++k) {
        json node = {{"translation", {0.0, 0.0, 1.0}}};
        if (k < 99) node["children"] = {k + 1};
        else node["mesh"] = 0;
        doc["nodes"].push_back(node);
    }
    const GltfMesh g = read_gltf(write_gltf("chain100", doc, bin));
    EXPECT_DOUBLE_EQ(g.V(0, 2), 100.0);
    json loop = doc;
    loop["nodes"][99]["children"] = {50};
    expect_refused(write_gltf("loop", loop, bin), "node 50 is reached twice (the hierarchy loops, or a node has two parents)");
    json two_parents = doc;
    two_parents["scenes"][0]["nodes"] = {0, 99};
    expect_refused(write_gltf("twoparents", two_parents, bin), "node 99 is reached twice");
    std::string deep = make_doc({square()}, bin = "").dump();
    deep.insert(deep.size() - 1, ",\"extras\":" + std::string(20000, '[') + std::string(20000, ']'));
    const std::string dir = temp_dir();
    write_text(dir + "/deep.bin", bin);
    expect_refused(write_text(dir + "/deep.gltf", deep), "JSON nested over 256 levels deep");
}
