#include "app/io/gltf_import.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "app/io/file_set.h"
#include "app/io/gltf_export.h"
#include "core/error.h"
#include "core/mesh/weld.h"
#include "core/mesh/mesh_io.h"

namespace bfree {

namespace {

using Matrix4 = Eigen::Matrix4d;

// Geometry is all bfree reads: images are not decoded (a missing texture is only a warning).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// tinygltf's message on one line, without the base64 of a data URI it quotes (40 KB of it
// had made a message too long to draw).
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ';';
    for (size_t at = text.find("base64,"); at != std::string::npos; at = text.find("base64,", at + 1)) {
        const size_t from = at + 7;
        size_t to = from;
        while (to < text.size() && (std::isalnum(static_cast<unsigned char>(text[to])) || text[to] == '+' || text[to] == '/' || text[to] == '='))
            ++to;
        if (to - from > 16) text.replace(from, to - from, "...");
    }
    return text;
}

// Extensions that change geometry in ways bfree cannot read; everything else only affects looks.
void refuse_extensions(const tinygltf::Model& model, const std::string& path) {
    auto used = [&](const std::string& name) {
        const auto& u = model.extensionsUsed;
        return std::find(u.begin(), u.end(), name) != u.end();
    };
    if (used("KHR_draco_mesh_compression"))
        throw IoError(path +
                      ": Draco-compressed meshes (KHR_draco_mesh_compression) are not supported; "
                      "decompress the file first");
    for (const std::string& ext : model.extensionsRequired) {
        if (ext == "EXT_meshopt_compression")
            throw IoError(path +
                          ": compressed buffers (EXT_meshopt_compression) are not supported; "
                          "decompress the file first");
        // Required means a reader that does not know it must not load the file (glTF 2.0
        // spec, 3.12). These change materials, images or lights (bfree reads no image), or
        // accessor types bfree reads anyway; KHR_texture_transform maps the texture, not
        // TEXCOORD_0, which is measured as stored (read_gltf notes it).
        static const char* const kHarmless[] = {"KHR_mesh_quantization", "KHR_lights_punctual", "KHR_texture_transform",
                                                "KHR_texture_basisu",    "EXT_texture_webp",    "EXT_texture_avif",
                                                "MSFT_texture_dds"};
        const bool harmless = ext.rfind("KHR_materials_", 0) == 0 ||
                              std::find(std::begin(kHarmless), std::end(kHarmless), ext) != std::end(kHarmless);
        if (!harmless) throw IoError(path + ": requires the extension " + ext + ", which bfree cannot read");
    }
}

double component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? *p / 255.0 : *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
        default:
            return 0.0;
    }
}

// Accessor `index` as count by components doubles (normalized integers mapped to [0,1] / [-1,1]).
Eigen::MatrixXd read_accessor(const tinygltf::Model& model, int index, const std::string& path,
                              const std::string& what) {
    const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
    if (index < 0 || index >= int(model.accessors.size())) throw IoError(path + ": " + name + " does not exist");
    const tinygltf::Accessor& acc = model.accessors[index];
    if (acc.sparse.isSparse) throw IoError(path + ": " + name + " is sparse; sparse accessors are not supported");
    if (acc.bufferView < 0 || acc.bufferView >= int(model.bufferViews.size()))
        throw IoError(path + ": " + name + " has no buffer view");
    const tinygltf::BufferView& view = model.bufferViews[acc.bufferView];
    if (view.buffer < 0 || view.buffer >= int(model.buffers.size()))
        throw IoError(path + ": " + name + " has no buffer");
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    const int comps = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
    const int size = tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType));
    const int stride = acc.ByteStride(view);
    if (comps <= 0 || size <= 0 || stride <= 0) throw IoError(path + ": " + name + " has an invalid type");
    // Elements closer than their size would overlap (a stride of 4 for VEC3 floats had read a mesh
    // out of shifted bytes).
    if (size_t(stride) < size_t(comps) * size_t(size))
        throw IoError(path + ": " + name + "'s buffer view has byteStride " + std::to_string(stride) + ", less than its " +
                      std::to_string(comps * size) + "-byte elements");
    // The view inside its buffer and the accessor inside its view, checked by differences so that
    // nothing wraps around (a byteOffset near 2^64 had read before the buffer).
    const size_t element = size_t(comps) * size_t(size);
    const bool view_fits = view.byteOffset <= data.size() && view.byteLength <= data.size() - view.byteOffset;
    const size_t left = view_fits && acc.byteOffset <= view.byteLength ? view.byteLength - acc.byteOffset : 0;
    const bool fits = view_fits && acc.byteOffset <= view.byteLength &&
                      (acc.count == 0 || (element <= left && acc.count - 1 <= (left - element) / size_t(stride)));
    if (!fits) throw IoError(path + ": " + name + " reads past the end of its buffer (truncated or missing .bin?)");
    const size_t start = view.byteOffset + acc.byteOffset;
    Eigen::MatrixXd out(Eigen::Index(acc.count), comps);
    for (size_t i = 0; i < acc.count; ++i)
        for (int c = 0; c < comps; ++c)
            out(Eigen::Index(i), c) =
                component(&data[start + i * stride + size_t(c) * size], acc.componentType, acc.normalized);
    return out;
}

Matrix4 local_matrix(const tinygltf::Node& node, int index, const std::string& path) {
    // A transform of the wrong length is no transform: refused, not taken as the identity.
    if ((!node.matrix.empty() && node.matrix.size() != 16) || (!node.translation.empty() && node.translation.size() != 3) ||
        (!node.rotation.empty() && node.rotation.size() != 4) || (!node.scale.empty() && node.scale.size() != 3))
        throw IoError(path + ": node " + std::to_string(index) + " has a matrix, translation, rotation or scale of the wrong length");
    Matrix4 M = Matrix4::Identity();
    if (node.matrix.size() == 16) {
        for (int k = 0; k < 16; ++k) M(k % 4, k / 4) = node.matrix[k];  // column-major
        return M;
    }
    Eigen::Affine3d T = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3)
        T.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        T.rotate(
            Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized());
    if (node.scale.size() == 3) T.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return T.matrix();
}

// Triangles of one primitive's index list in its draw mode; empty for points and lines.
std::vector<std::array<int, 3>> triangles(const std::vector<int>& idx, int mode) {
    std::vector<std::array<int, 3>> tris;
    const size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES || mode == -1) {
        for (size_t i = 0; i + 2 < n; i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < n; ++i)  // every other triangle reversed keeps one winding
            tris.push_back(i % 2 == 0 ? std::array<int, 3>{idx[i], idx[i + 1], idx[i + 2]}
                                      : std::array<int, 3>{idx[i + 1], idx[i], idx[i + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (size_t i = 1; i + 1 < n; ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
    }
    return tris;
}

bool is_triangle_mode(int mode) {
    return mode == -1 || mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Collects the merged geometry while walking the scene.
struct Collector {
    const tinygltf::Model& model;
    const std::string& path;
    std::vector<Eigen::RowVector3d> V;
    std::vector<Eigen::RowVector2d> UV;
    std::vector<double> source;  // _BFREE_VERTEX of the primitives that have it
    std::vector<std::array<int, 3>> F;
    int primitives = 0, ignored = 0, without_uv = 0, with_source = 0;
    std::vector<char> visited = {};  // per node, by visit()
    static constexpr int kMaxNodeDepth = 10000;

    void add_primitive(const tinygltf::Primitive& prim, const Matrix4& M) {
        if (prim.extensions.count("KHR_draco_mesh_compression"))
            throw IoError(path +
                          ": Draco-compressed meshes (KHR_draco_mesh_compression) are not supported; "
                          "decompress the file first");
        if (!is_triangle_mode(prim.mode)) {
            ++ignored;
            return;
        }
        const auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) throw IoError(path + ": a triangle primitive has no POSITION");
        require_layout(pos->second, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, "POSITION", "VEC3 of floats (5126)");
        const Eigen::MatrixXd P = read_accessor(model, pos->second, path, "POSITION");
        std::vector<int> idx;
        if (prim.indices >= 0) {
            // glTF indices are unsigned integers; a float accessor could hold NaN or 0.5.
            require_layout(prim.indices, TINYGLTF_TYPE_SCALAR,
                           {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                           "indices", "SCALAR unsigned integers (5121, 5123, 5125)");
            const Eigen::MatrixXd I = read_accessor(model, prim.indices, path, "indices");
            for (Eigen::Index i = 0; i < I.rows(); ++i) {
                if (!(I(i, 0) >= 0 && I(i, 0) < double(P.rows())))
                    throw IoError(path + ": index " + std::to_string(long(I(i, 0))) + " out of range (" +
                                  std::to_string(P.rows()) + " vertices)");
                idx.push_back(int(I(i, 0)));
            }
        } else {
            for (Eigen::Index i = 0; i < P.rows(); ++i) idx.push_back(int(i));
        }
        if ((prim.mode == TINYGLTF_MODE_TRIANGLES || prim.mode == -1) && idx.size() % 3 != 0)
            throw IoError(path + ": a triangle list of " + std::to_string(idx.size()) +
                          " indices (not a multiple of 3: truncated?)");
        // A scale of 0 flattens the mesh (it had read as "duplicate faces").
        if (const double det = M.topLeftCorner<3, 3>().determinant(); !(std::abs(det) > 0) || !std::isfinite(det))
            throw IoError(path + ": a mesh's node transform is singular (a scale of 0?): it flattens the mesh");
        const int base = int(V.size());
        for (Eigen::Index i = 0; i < P.rows(); ++i) {
            const Eigen::Vector4d p = M * Eigen::Vector4d(P(i, 0), P(i, 1), P(i, 2), 1.0);
            V.push_back(p.head<3>().transpose());
        }
        add_texcoords(prim, P.rows());
        add_source(prim, P.rows());
        const bool mirrored = M.topLeftCorner<3, 3>().determinant() < 0;  // a mirror flips the winding
        for (auto t : triangles(idx, prim.mode)) {
            if (mirrored) std::swap(t[1], t[2]);
            F.push_back({base + t[0], base + t[1], base + t[2]});
        }
        ++primitives;
    }

    // What the spec allows an attribute: a POSITION of bytes had read as a mesh of duplicate
    // faces, and VEC3 indices as a buffer overrun. (A missing accessor is read_accessor's error.)
    void require_layout(int index, int type, std::initializer_list<int> components, const char* what, const char* allowed) const {
        if (index < 0 || index >= int(model.accessors.size())) return;
        const tinygltf::Accessor& acc = model.accessors[index];
        if (acc.type != type || std::find(components.begin(), components.end(), acc.componentType) == components.end())
            throw IoError(path + ": " + what + " accessor " + std::to_string(index) + " is type " +
                          std::to_string(acc.type) + ", component type " + std::to_string(acc.componentType) +
                          "; glTF requires " + what + " to be " + allowed);
    }

    void add_texcoords(const tinygltf::Primitive& prim, Eigen::Index count) {
        const auto tc = prim.attributes.find("TEXCOORD_0");
        if (tc == prim.attributes.end()) {
            ++without_uv;
            UV.resize(V.size(), Eigen::RowVector2d::Zero());
            return;
        }
        const Eigen::MatrixXd T = read_accessor(model, tc->second, path, "TEXCOORD_0");
        if (T.rows() != count || T.cols() != 2) throw IoError(path + ": TEXCOORD_0 does not match POSITION");
        for (Eigen::Index i = 0; i < T.rows(); ++i) UV.emplace_back(T(i, 0), 1.0 - T(i, 1));
    }

    // bfree's own vertex ids (gltf_export.h); one of another type or count is someone else's.
    void add_source(const tinygltf::Primitive& prim, Eigen::Index count) {
        const auto s = prim.attributes.find(kSourceVertexAttribute);
        if (s == prim.attributes.end() || s->second < 0 || s->second >= int(model.accessors.size())) return;
        const tinygltf::Accessor& acc = model.accessors[s->second];
        if (acc.type != TINYGLTF_TYPE_SCALAR || acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
            Eigen::Index(acc.count) != count || acc.sparse.isSparse || acc.bufferView < 0)
            return;
        Eigen::MatrixXd S;
        try {
            S = read_accessor(model, s->second, path, kSourceVertexAttribute);
        } catch (const IoError&) {
            return;  // unreadable: the vertices are welded by position
        }
        source.insert(source.end(), S.data(), S.data() + S.rows());
        ++with_source;
    }

    // glTF's nodes form trees: a node reached twice loops or has two parents. (A depth limit had
    // stood for both, and refused a plain chain of 66 nodes as a loop.)
    void visit(int node_index, const Matrix4& parent, int depth) {
        if (node_index < 0 || node_index >= int(model.nodes.size()))
            throw IoError(path + ": node " + std::to_string(node_index) + " does not exist (" +
                          std::to_string(model.nodes.size()) + " nodes)");
        visited.resize(model.nodes.size(), 0);
        if (visited[node_index]++)
            throw IoError(path + ": node " + std::to_string(node_index) +
                          " is reached twice (the hierarchy loops, or a node has two parents); glTF requires trees");
        if (depth > kMaxNodeDepth)  // each level is a stack frame
            throw IoError(path + ": nodes nested over " + std::to_string(kMaxNodeDepth) + " levels deep");
        const tinygltf::Node& node = model.nodes[node_index];
        const Matrix4 M = parent * local_matrix(node, node_index, path);
        if (node.mesh >= 0) add_mesh(node.mesh, M);
        for (int child : node.children) visit(child, M, depth + 1);
    }

    void add_mesh(int mesh_index, const Matrix4& M) {
        if (mesh_index >= int(model.meshes.size()))
            throw IoError(path + ": mesh " + std::to_string(mesh_index) + " does not exist");
        for (const tinygltf::Primitive& prim : model.meshes[mesh_index].primitives) add_primitive(prim, M);
    }
};

// A GLB header's little-endian 32-bit field at `bytes`.
uint32_t le32(const unsigned char* bytes) {
    return bytes[0] | bytes[1] << 8 | bytes[2] << 16 | uint32_t(bytes[3]) << 24;
}

// tinygltf reads a GLB of any header version; version 1 (glTF 1.0's KHR_binary_glTF) lays its
// chunks out otherwise, and a later one may.
void check_glb_version(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char header[8] = {};
    if (!in.read(reinterpret_cast<char*>(header), sizeof header) || std::memcmp(header, "glTF", 4) != 0) return;
    const uint32_t version = le32(header + 4);
    if (version != 2)
        throw IoError(path + ": GLB header version " + std::to_string(version) + "; bfree reads GLB version 2 (glTF 2.0)");
}

// tinygltf's JSON parser recurses once per level of [ and {: 20,000 levels (a 40 KB file)
// overflowed the stack. No glTF needs more than a few dozen. Read as a stream (a .gltf's
// embedded buffers can be hundreds of MB): the whole .gltf, or a .glb's JSON chunk.
void check_json_nesting(const std::string& path, bool glb) {
    constexpr int kMaxDepth = 256;
    std::ifstream in(path, std::ios::binary);
    uint64_t length = UINT64_MAX;
    if (glb) {
        unsigned char header[20] = {};
        if (!in.read(reinterpret_cast<char*>(header), sizeof header) || std::memcmp(header, "glTF", 4) != 0) return;
        length = le32(header + 12);  // the JSON chunk's
    }
    int depth = 0;
    bool in_string = false, escaped = false;
    uint64_t i = 0;
    for (std::istreambuf_iterator<char> it(in), end; it != end && i < length; ++it, ++i) {
        const char c = *it;
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth)
                throw IoError(path + ": JSON nested over " + std::to_string(kMaxDepth) + " levels deep (byte " +
                              std::to_string(i + (glb ? 20 : 0)) + "); not a glTF bfree reads");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

tinygltf::Model load_model(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw IoError(path + ": is a directory, not a mesh file");
    if (!std::ifstream(path)) throw IoError(path + ": cannot open file (missing or unreadable)");
    check_json_nesting(path, lower_extension(path) == ".glb");
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skip_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = lower_extension(path) == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                                       : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) {
        // tinygltf's words alone ("Invalid magic.") do not say what the file was taken for.
        const std::string kind = lower_extension(path) == ".glb" ? "not a valid GLB file" : "not a valid glTF file";
        throw IoError(path + ": " + kind + (err.empty() ? "" : ": " + one_line(err)));
    }
    if (lower_extension(path) == ".glb") check_glb_version(path);
    return model;
}

}  // namespace

bool is_gltf_extension(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".gltf" || ext == ".glb";
}

GltfMesh read_gltf(const std::string& path) {
    const tinygltf::Model model = load_model(path);
    if (model.asset.version.rfind("2.", 0) != 0)
        throw IoError(path + ": asset.version is '" + model.asset.version + "'; bfree reads glTF 2.0");
    refuse_extensions(model, path);
    Collector c{model, path, {}, {}, {}, {}};
    if (!model.scenes.empty()) {
        if (model.defaultScene >= int(model.scenes.size()))
            throw IoError(path + ": scene " + std::to_string(model.defaultScene) + " does not exist (" +
                          std::to_string(model.scenes.size()) + " scenes)");
        const int scene = std::max(model.defaultScene, 0);
        for (int node : model.scenes[scene].nodes) c.visit(node, Matrix4::Identity(), 0);
    } else {
        for (int m = 0; m < int(model.meshes.size()); ++m) c.add_mesh(m, Matrix4::Identity());
    }
    if (c.F.empty()) {
        if (c.ignored > 0)
            throw IoError(path + ": only point or line primitives (" + std::to_string(c.ignored) +
                          "); bfree needs triangles");
        throw IoError(path + ": no triangles (no mesh with a triangle primitive in the scene)");
    }
    GltfMesh out;
    out.V.resize(Eigen::Index(c.V.size()), 3);
    for (size_t i = 0; i < c.V.size(); ++i) out.V.row(Eigen::Index(i)) = c.V[i];
    out.F.resize(Eigen::Index(c.F.size()), 3);
    for (size_t f = 0; f < c.F.size(); ++f) out.F.row(Eigen::Index(f)) << c.F[f][0], c.F[f][1], c.F[f][2];
    if (c.without_uv == 0) {
        out.UV.resize(Eigen::Index(c.UV.size()), 2);
        for (size_t i = 0; i < c.UV.size(); ++i) out.UV.row(Eigen::Index(i)) = c.UV[i];
    } else if (c.without_uv < c.primitives) {
        out.notes.push_back(std::to_string(c.without_uv) + " of " + std::to_string(c.primitives) +
                            " primitives have no TEXCOORD_0; texture coordinates dropped");
    }
    const auto& used = model.extensionsUsed;
    if (out.UV.rows() > 0 && std::find(used.begin(), used.end(), "KHR_texture_transform") != used.end())
        out.notes.push_back("KHR_texture_transform ignored: TEXCOORD_0 is measured as stored");
    out.primitives = c.primitives;
    const double n = double(c.V.size());
    if (c.primitives == 1 && c.with_source == 1 &&
        std::all_of(c.source.begin(), c.source.end(), [n](double s) { return s >= 0 && s < n && s == std::floor(s); }))
        out.source_vertex.assign(c.source.begin(), c.source.end());
    if (c.primitives > 1)
        out.notes.push_back("merged " + std::to_string(c.primitives) + " triangle primitives into one mesh");
    if (c.ignored > 0) out.notes.push_back(std::to_string(c.ignored) + " point/line primitives ignored");
    return out;
}

namespace {

// The glTF vertex -> welded vertex map by g.source_vertex, the ids in ascending order becoming V's
// rows (the uncut mesh's own order where every id is used); empty when there are no ids, or an id
// has two positions (then they are not bfree's export's).
std::vector<int> weld_by_source(const GltfMesh& g, RowMatrix3d& V) {
    const std::vector<int>& source = g.source_vertex;
    if (source.empty()) return {};
    std::vector<int> slot(size_t(g.V.rows()), -1);
    for (int id : source) slot[size_t(id)] = 0;
    int n = 0;
    for (int& s : slot)
        if (s == 0) s = n++;
    V.resize(n, 3);
    std::vector<char> placed(size_t(n), 0);
    std::vector<int> welded(source.size());
    for (size_t i = 0; i < source.size(); ++i) {
        const int k = slot[size_t(source[i])];
        if (!placed[size_t(k)]) V.row(k) = g.V.row(Eigen::Index(i));
        else if (V.row(k) != g.V.row(Eigen::Index(i))) return {};
        placed[size_t(k)] = 1;
        welded[i] = k;
    }
    return welded;
}

// The same for every vertex at identical positions.
std::vector<int> weld_by_position(const GltfMesh& g, RowMatrix3d& V) {
    PositionWelder weld;
    std::vector<int> welded(size_t(g.V.rows()));
    for (Eigen::Index i = 0; i < g.V.rows(); ++i) welded[size_t(i)] = weld.add({g.V(i, 0), g.V(i, 1), g.V(i, 2)});
    const auto& unique = weld.positions();
    V.resize(Eigen::Index(unique.size()), 3);
    for (size_t i = 0; i < unique.size(); ++i) V.row(Eigen::Index(i)) << unique[i][0], unique[i][1], unique[i][2];
    return welded;
}

}  // namespace

MeshFile read_gltf_mesh(const std::string& path) {
    GltfMesh g = read_gltf(path);
    MeshFile out;
    std::vector<int> welded = weld_by_source(g, out.mesh.V);
    const bool by_source = !welded.empty();
    if (!by_source) welded = weld_by_position(g, out.mesh.V);
    out.mesh.F = g.F.unaryExpr([&](int v) { return welded[size_t(v)]; });
    if (g.UV.rows() > 0) {
        out.UV = g.UV;
        out.FUV = g.F;
    }
    out.notes = g.notes;
    if (out.mesh.V.rows() < g.V.rows())
        out.notes.push_back("welded " + std::to_string(g.V.rows()) + " glTF vertices " +
                            (by_source ? "by bfree's vertex ids (" + std::string(kSourceVertexAttribute) + ")"
                                       : "at identical positions") +
                            " into " + std::to_string(out.mesh.V.rows()));
    return out;
}

namespace {

// "%20" -> " ", as tinygltf reads a URI (its own decoder is internal to it).
std::string percent_decoded(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else out += uri[i];
    }
    return out;
}

}  // namespace

std::vector<std::string> gltf_external_files(const std::string& path) {
    if (lower_extension(path) != ".gltf") return {};
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return {};
    std::vector<std::string> files;
    for (const char* list : {"buffers", "images"}) {
        const auto it = j.find(list);
        if (it == j.end() || !it->is_array()) continue;
        for (const nlohmann::json& item : *it) {
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string uri = item["uri"];
            if (uri.rfind("data:", 0) == 0) continue;
            files.push_back((std::filesystem::path(path).parent_path() / percent_decoded(uri)).string());
        }
    }
    return files;
}

}  // namespace bfree
