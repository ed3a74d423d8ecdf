#include "app/io/gltf_export.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "app/io/checker_texture.h"
#include "app/io/file_set.h"
#include "app/io/json_text.h"
#include "core/error.h"
#include "core/metrics/boundary_intersections.h"
#include "core/metrics/distortion.h"
#include "core/mesh/mesh_io.h"

namespace bfree {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kNearest = 9728, kLinearMipmapLinear = 9987, kRepeat = 10497;

// The JSON document and its one binary buffer, built together.
struct GltfParts {
    json doc;
    std::string bin;
    std::string png;  // the checker texture, inside `bin` too when embedded
};

int add_view(GltfParts& g, const void* data, size_t bytes, int target) {
    while (g.bin.size() % 4 != 0) g.bin.push_back('\0');  // every view starts 4-aligned
    json view = {{"buffer", 0}, {"byteOffset", g.bin.size()}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    g.bin.append(static_cast<const char*>(data), bytes);
    g.doc["bufferViews"].push_back(view);
    return int(g.doc["bufferViews"].size()) - 1;
}

// Float attribute of `dims` components per vertex; min/max where glTF requires them.
int add_floats(GltfParts& g, const std::vector<float>& values, int dims, bool bounds) {
    const size_t count = values.size() / dims;
    json acc = {{"bufferView", add_view(g, values.data(), values.size() * sizeof(float), kArrayBuffer)},
                {"componentType", kFloat},
                {"count", count},
                {"type", dims == 1 ? "SCALAR" : dims == 2 ? "VEC2" : "VEC3"}};
    if (bounds && count > 0) {
        std::vector<float> lo(values.begin(), values.begin() + dims), hi = lo;
        for (size_t i = 0; i < values.size(); ++i) {
            lo[i % dims] = std::min(lo[i % dims], values[i]);
            hi[i % dims] = std::max(hi[i % dims], values[i]);
        }
        acc["min"] = lo;
        acc["max"] = hi;
    }
    g.doc["accessors"].push_back(acc);
    return int(g.doc["accessors"].size()) - 1;
}

int add_indices(GltfParts& g, const RowMatrix3i& F) {
    std::vector<uint32_t> idx(size_t(F.rows()) * 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f)
        for (int k = 0; k < 3; ++k) idx[size_t(f) * 3 + k] = uint32_t(F(f, k));
    g.doc["accessors"].push_back({{"bufferView", add_view(g, idx.data(), idx.size() * 4, kElementArrayBuffer)},
                                  {"componentType", kUnsignedInt},
                                  {"count", idx.size()},
                                  {"type", "SCALAR"}});
    return int(g.doc["accessors"].size()) - 1;
}

template <class Matrix>
std::vector<float> to_floats(const Matrix& M) {
    std::vector<float> out(size_t(M.rows()) * M.cols());
    for (Eigen::Index i = 0; i < M.rows(); ++i)
        for (Eigen::Index j = 0; j < M.cols(); ++j) out[size_t(i) * M.cols() + j] = float(M(i, j));
    return out;
}

// Where the mesh lies far from the origin (its bounding box's centre further out than the box is
// wide), the positions are stored about that centre and the node moves them back: in 32-bit
// floats at their own place, nefertiti moved 1e6 away had come back at qc_mean 1.21 for 1.09.
Eigen::RowVector3d position_offset(const Mesh& m) {
    if (m.num_vertices() == 0) return Eigen::RowVector3d::Zero();
    const Eigen::RowVector3d lo = m.V.colwise().minCoeff(), hi = m.V.colwise().maxCoeff();
    const Eigen::RowVector3d centre = 0.5 * (lo + hi);
    return centre.cwiseAbs().maxCoeff() > (hi - lo).maxCoeff() ? centre : Eigen::RowVector3d::Zero();
}

// glTF's texture origin is the top-left corner: t = 1 - v keeps the texture unmirrored.
std::vector<float> texcoords(const RowMatrix2d& UV) {
    RowMatrix2d unit = to_unit(UV, unit_frame(UV));
    unit.col(1) = (1.0 - unit.col(1).array()).matrix();
    return to_floats(unit);
}

// TEXCOORD_0 as a reader gets it back, in unit coordinates (t flipped again).
RowMatrix2d stored_unit_uv(const RowMatrix2d& UV) {
    const std::vector<float> st = texcoords(UV);
    RowMatrix2d unit(UV.rows(), 2);
    for (Eigen::Index v = 0; v < UV.rows(); ++v) unit.row(v) << double(st[2 * v]), 1.0 - double(st[2 * v + 1]);
    return unit;
}

std::vector<float> linear_colors(const ExportInput& in, const HeatmapScale& scale) {
    const RowMatrix3d srgb =
        vertex_heat_colors(in.disk.mesh.F, in.disk.mesh.num_vertices(), map_distortion(in, 0), scale);
    return to_floats(srgb.unaryExpr([](double c) { return srgb_to_linear(c); }));
}

json heatmap_json(const HeatmapScale& scale, const std::string& stage) {
    return {{"quantity", scale.quantity()},
            {"stage", stage},
            {"range", {scale.lo, scale.hi}},
            {"colormap", scale.colormap()},
            {"flipped_color", {kFlippedColor[0], kFlippedColor[1], kFlippedColor[2]}},
            {"vertex_value", "3D-area-weighted mean of the incident faces"}};
}

json primitive(GltfParts& g, const ExportInput& in, const ExportOptions& o, json& texcoord_names) {
    const Mesh& m = in.disk.mesh;
    RowMatrix3d N = vertex_normals(in.original);  // of the uncut mesh: seams stay smooth
    RowMatrix3d disk_normals(m.num_vertices(), 3);
    for (int v = 0; v < m.num_vertices(); ++v) disk_normals.row(v) = N.row(in.disk.to_original[v]);
    // Each vertex's vertex of the uncut mesh (floats: glTF allows no unsigned ints in attributes;
    // exact below 2^24), so an import welds the seam copies and only those: welded by position,
    // a mesh's own coincident vertices had become one (elephant-with-holes: 65 non-manifold).
    const RowMatrix3d stored = m.V.rowwise() - position_offset(m);
    json attributes = {{"POSITION", add_floats(g, to_floats(stored), 3, true)},
                       {"NORMAL", add_floats(g, to_floats(disk_normals), 3, false)}};
    if (in.original.num_vertices() < (1 << 24)) {
        std::vector<float> source(size_t(m.num_vertices()));
        for (int v = 0; v < m.num_vertices(); ++v) source[size_t(v)] = float(in.disk.to_original[v]);
        attributes[kSourceVertexAttribute] = add_floats(g, source, 1, false);
    }
    const size_t maps = o.all_stages_uv ? in.maps.size() : 1;
    for (size_t k = 0; k < maps; ++k) {
        attributes["TEXCOORD_" + std::to_string(k)] = add_floats(g, texcoords(in.maps[k].UV), 2, false);
        texcoord_names["TEXCOORD_" + std::to_string(k)] = in.maps[k].name;
    }
    if (o.heatmap != Heatmap::None) {
        const HeatmapScale scale = heatmap_scale(o.heatmap, in.maps[0].metrics);
        attributes["COLOR_0"] = add_floats(g, linear_colors(in, scale), 3, false);
        g.doc["asset"]["extras"]["bfree"]["heatmap"] = heatmap_json(scale, in.maps[0].name);
    }
    return {{"attributes", attributes}, {"indices", add_indices(g, m.F)}, {"material", 0}, {"mode", 4}};
}

// Percent-encodes everything but RFC 3986 unreserved characters (file names may hold spaces).
std::string uri_encode(const std::string& name) {
    std::string out;
    for (unsigned char c : name) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
            out.push_back(char(c));
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

// The whole document. Empty uris: buffer and image are embedded (GLB).
GltfParts build(const ExportInput& in, const ExportOptions& o, const std::string& bin_uri, const std::string& png_uri) {
    check_export_options(o);
    if (in.maps.empty()) throw InvalidInputError("export_gltf: no map to export");
    GltfParts g;
    g.doc = {{"asset", {{"version", "2.0"}, {"generator", "bfree (boundary-free parameterization)"}}},
             {"scene", 0},
             {"scenes", json::array({{{"nodes", json::array({0})}}})},
             {"bufferViews", json::array()},
             {"accessors", json::array()}};
    g.doc["asset"]["extras"]["bfree"] = export_metadata(in, o);
    const std::string name = in.source.empty() ? "bfree" : file_name_of(in.source);
    json texcoord_names = json::object();
    json prim = primitive(g, in, o, texcoord_names);
    g.doc["asset"]["extras"]["bfree"]["texcoords"] = texcoord_names;
    g.doc["nodes"] = json::array({{{"mesh", 0}, {"name", name}}});
    if (const Eigen::RowVector3d t = position_offset(in.disk.mesh); !t.isZero())
        g.doc["nodes"][0]["translation"] = {t.x(), t.y(), t.z()};
    g.doc["meshes"] = json::array(
        {{{"name", name}, {"primitives", json::array({prim})}, {"extras", {{"texcoords", texcoord_names}}}}});
    g.doc["materials"] =
        json::array({{{"name", "bfree checker " + std::to_string(o.checkers) + "x" + std::to_string(o.checkers)},
                      {"doubleSided", true},
                      {"pbrMetallicRoughness",
                       {{"baseColorTexture", {{"index", 0}, {"texCoord", 0}}},
                        {"metallicFactor", 0.0},
                        {"roughnessFactor", 1.0}}}}});
    g.doc["samplers"] = json::array(
        {{{"magFilter", kNearest}, {"minFilter", kLinearMipmapLinear}, {"wrapS", kRepeat}, {"wrapT", kRepeat}}});
    g.doc["textures"] = json::array({{{"sampler", 0}, {"source", 0}}});
    g.png = encode_png(checker_texture(o.texture_size, o.checkers));
    if (png_uri.empty()) {
        g.doc["images"] =
            json::array({{{"bufferView", add_view(g, g.png.data(), g.png.size(), 0)}, {"mimeType", "image/png"}}});
    } else {
        g.doc["images"] = json::array({{{"uri", uri_encode(png_uri)}, {"mimeType", "image/png"}}});
    }
    while (g.bin.size() % 4 != 0) g.bin.push_back('\0');
    g.doc["buffers"] = json::array({{{"byteLength", g.bin.size()}}});
    if (!bin_uri.empty()) g.doc["buffers"][0]["uri"] = uri_encode(bin_uri);
    return g;
}

void put_u32(std::string& out, uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);  // GLB is little-endian, like every platform bfree builds on
    out.append(b, 4);
}

std::string glb_of(const GltfParts& g) {
    std::string json_chunk = json_text(g.doc);
    while (json_chunk.size() % 4 != 0) json_chunk.push_back(' ');
    std::string out;
    put_u32(out, 0x46546C67);  // "glTF"
    put_u32(out, 2);
    put_u32(out, uint32_t(12 + 8 + json_chunk.size() + 8 + g.bin.size()));
    put_u32(out, uint32_t(json_chunk.size()));
    put_u32(out, 0x4E4F534A);  // "JSON"
    out += json_chunk;
    put_u32(out, uint32_t(g.bin.size()));
    put_u32(out, 0x004E4942);  // "BIN\0"
    out += g.bin;
    return out;
}

// glTF keeps positions in 32-bit floats: a mesh beyond 3.4e38 across would be written as inf, one
// whose edges are under about 1e-38 as coinciding points (silent garbage, exit 0).
void require_float_positions(const Mesh& m, const std::string& path) {
    const Eigen::MatrixXf P = (m.V.rowwise() - position_offset(m)).cast<float>();
    bool fits = P.allFinite();
    for (int f = 0; fits && f < m.num_faces(); ++f)
        for (int k = 0; k < 3; ++k)
            fits = fits && P.row(m.F(f, k)) != P.row(m.F(f, (k + 1) % 3));
    if (fits) return;
    std::ostringstream why;
    why << std::setprecision(3) << path << ": glTF stores positions as 32-bit floats, and this mesh's coordinates (largest "
        << m.V.cwiseAbs().maxCoeff() << ") do not fit them; write an .obj (full precision) or rescale the mesh";
    throw IoError(why.str());
}

}  // namespace

std::string glb_bytes(const ExportInput& input, const ExportOptions& options) {
    return glb_of(build(input, options, "", ""));
}

void export_gltf(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".glb" || ext == ".gltf") require_float_positions(input.disk.mesh, path);
    if (ext == ".glb") {
        write_files_atomic({{path, glb_bytes(input, options)}});
    } else if (ext == ".gltf") {
        const std::string bin = replace_extension(path, ".bin"), png = replace_extension(path, ".png");
        const GltfParts g = build(input, options, file_name_of(bin), file_name_of(png));
        write_files_atomic({{bin, g.bin}, {png, g.png}, {path, json_text(g.doc, 1) + "\n"}});
    } else {
        throw IoError(path + ": unknown glTF extension '" + ext + "' (expected .gltf or .glb)");
    }
}

std::string gltf_precision_note(const ExportInput& in) {
    if (in.maps.empty()) return "";
    const Mesh& disk = in.disk.mesh;
    const DistortionSummary& map = in.maps[0].metrics;  // the map's own, measured already
    const RowMatrix2d stored_uv = stored_unit_uv(in.maps[0].UV);
    const DistortionSummary stored = summarize(face_distortion(disk.V, disk.F, stored_uv, disk.F, Measure::NoAngles),
                                               int(boundary_self_intersections(disk.F, stored_uv).size()));
    auto faults = [](const DistortionSummary& s) { return s.flipped + s.degenerate + s.boundary_self_intersections; };
    if (faults(stored) <= faults(map)) return "";
    std::ostringstream note;
    note << "glTF's 32-bit texture coordinates round squeezed faces of the " << in.maps[0].name << " map: "
         << stored.flipped << " flipped, " << stored.degenerate << " degenerate, " << stored.boundary_self_intersections
         << " boundary crossings in the file, against " << map.flipped << ", " << map.degenerate << ", "
         << map.boundary_self_intersections << " in the map (an .obj keeps full precision)";
    return note.str();
}

}  // namespace bfree
