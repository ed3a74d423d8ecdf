#include "core/mesh/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/mesh/triangulate_polygon.h"
#include "core/mesh/weld.h"

namespace bfree {
namespace {


// A parse failure: carries the line number so read_mesh can name it.
struct ParseError {
    std::string what;
    long line;  // 1-based, 0 when not line-related
};

[[noreturn]] void fail(const std::string& what, long line = 0) { throw ParseError{what, line}; }

// The C locale's isspace, inline: the library call per character was a tenth of the parse.
constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a line into whitespace-separated tokens without copying.
struct Tokens {
    std::vector<std::string_view> items;
    void split(std::string_view line) {
        items.clear();
        size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && is_space(line[i])) ++i;
            size_t j = i;
            while (j < line.size() && !is_space(line[j])) ++j;
            if (j > i) items.push_back(line.substr(i, j - i));
            i = j;
        }
    }
};

bool parse_double(std::string_view s, double& out) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_long(std::string_view s, long& out) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size();
}

double need_double(std::string_view s, long line, const char* what) {
    double v;
    if (!parse_double(s, v)) fail(std::string("expected a number for ") + what + ", got " + quoted_excerpt(s), line);
    return v;
}

long need_long(std::string_view s, long line, const char* what) {
    long v;
    if (!parse_long(s, v)) fail(std::string("expected an integer for ") + what + ", got " + quoted_excerpt(s), line);
    return v;
}

// Iterates lines of a text buffer, tracking the line number.
struct LineReader {
    std::string_view text;
    size_t pos = 0;
    long number = 0;
    bool next(std::string_view& line) {
        if (pos >= text.size()) return false;
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        line = text.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos = end + 1;
        ++number;
        return true;
    }
};

std::string_view strip_comment(std::string_view line) {
    auto hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

// A corner equal to the one before it (around the loop) is the same corner twice, a triangle
// stored as a quad ("f 1 2 3 3"): dropped, with its texture corner. Only other repeats fold.
void drop_repeated_neighbours(std::vector<long>& poly, std::vector<long>& uv) {
    if (poly.size() <= 3) return;
    std::vector<long> p, t;
    for (size_t k = 0; k < poly.size(); ++k)
        if (poly[k] != poly[(k + poly.size() - 1) % poly.size()]) {
            p.push_back(poly[k]);
            if (!uv.empty()) t.push_back(uv[k]);
        }
    if (p.empty()) return;  // every corner the same: left to the corner count's error
    poly = std::move(p);
    if (!uv.empty()) uv = std::move(t);
}

// Collects the file's faces, checked, flat (a face's corners from start[f] to start[f + 1]);
// finish() triangulates the polygons (triangulate_polygon) once every position is read (a PLY's
// faces may come before its vertices).
struct FaceBuilder {
    std::vector<int> corners, uv;  // uv: one per corner, or empty (no face has texture corners)
    std::vector<size_t> start{0};
    std::vector<long> line;  // per face; 0: none
    int polygons = 0;
    int index_base = 0;  // how the file numbers vertices, for messages (OBJ counts from 1)
    int faces() const { return int(line.size()); }
    void add(std::vector<long> poly, std::vector<long> poly_uv, long nv, long ln) {
        drop_repeated_neighbours(poly, poly_uv);
        if (poly.size() < 3) fail("face with " + std::to_string(poly.size()) + " corners", ln);
        for (long v : poly)
            if (v < 0 || v >= nv)
                fail("face references vertex " + std::to_string(v + index_base) + " but the file defines " +
                         std::to_string(nv) + " vertices before it", ln);
        if (poly.size() > 3) {
            // Its triangles would overlap each other (5 0 1 2 3 1: folded over each other,
            // every one of them well shaped): refused, as no triangle check could see it.
            std::vector<long> sorted = poly;
            std::sort(sorted.begin(), sorted.end());
            if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
                fail("polygon of " + std::to_string(poly.size()) + " corners repeats vertex " +
                         std::to_string(*twice + index_base),
                     ln);
            ++polygons;
        }
        for (long v : poly) corners.push_back(int(v));
        for (long t : poly_uv) uv.push_back(int(t));
        start.push_back(corners.size());
        line.push_back(ln);
    }
};

// The corners of one face of `faces` as triangles (a triangle as it is), in file order.
template <class Emit>
void face_triangles(const FaceBuilder& faces, int f, const std::vector<std::array<double, 3>>& verts,
                    std::vector<std::array<double, 3>>& scratch, Emit emit) {
    const size_t b = faces.start[size_t(f)], n = faces.start[size_t(f) + 1] - b;
    if (n == 3) return emit(std::array<int, 3>{0, 1, 2}, b);
    scratch.clear();
    for (size_t k = 0; k < n; ++k) scratch.push_back(verts[size_t(faces.corners[b + k])]);
    const PolygonTriangles t = triangulate_polygon(scratch);
    if (!t.flat)
        fail(std::string(faces.line[size_t(f)] > 0 ? "" : "face " + std::to_string(f) + " (counting from 0): ") +
                 "polygon of " + std::to_string(n) + " corners crosses or touches itself in its plane (no "
                 "triangulation of it keeps every triangle facing one way); split it into simple polygons",
             faces.line[size_t(f)]);
    for (const auto& tri : t.triangles) emit(tri, b);
}

// The mesh from the file's vertices and faces; returns the texture triangles, where the faces
// have texture corners (OBJ).
std::vector<std::array<int, 3>> finish(MeshFile& out, const std::vector<std::array<double, 3>>& verts,
                                       const FaceBuilder& faces, std::vector<long> vertex_lines = {}) {
    out.mesh.V.resize(Eigen::Index(verts.size()), 3);
    for (size_t i = 0; i < verts.size(); ++i)
        out.mesh.V.row(Eigen::Index(i)) << verts[i][0], verts[i][1], verts[i][2];
    size_t triangles = 0;
    for (int f = 0; f < faces.faces(); ++f) triangles += faces.start[size_t(f) + 1] - faces.start[size_t(f)] - 2;
    out.mesh.F.resize(Eigen::Index(triangles), 3);
    std::vector<std::array<int, 3>> uv_tris;
    const bool with_uv = !faces.uv.empty() && faces.uv.size() == faces.corners.size();  // every face has them
    if (with_uv) uv_tris.reserve(triangles);
    std::vector<int> tri_face;   // the file's face of each triangle
    std::vector<long> tri_line;  // and its line
    tri_face.reserve(triangles);
    tri_line.reserve(triangles);
    std::vector<std::array<double, 3>> scratch;
    Eigen::Index row = 0;
    for (int f = 0; f < faces.faces(); ++f)
        face_triangles(faces, f, verts, scratch, [&](const std::array<int, 3>& t, size_t b) {
            out.mesh.F.row(row++) << faces.corners[b + size_t(t[0])], faces.corners[b + size_t(t[1])],
                faces.corners[b + size_t(t[2])];
            if (with_uv) uv_tris.push_back({faces.uv[b + size_t(t[0])], faces.uv[b + size_t(t[1])], faces.uv[b + size_t(t[2])]});
            tri_face.push_back(f);
            tri_line.push_back(faces.line[size_t(f)]);
        });
    out.polygons_triangulated = faces.polygons;
    out.origin = {std::move(tri_face), std::move(tri_line), std::move(vertex_lines)};
    if (faces.polygons > 0)
        out.notes.push_back(std::to_string(faces.polygons) + (faces.polygons == 1 ? " polygon" : " polygons") +
                            " triangulated");
    if (out.mesh.F.rows() == 0) fail("no faces");
    return uv_tris;
}

// ---------------------------------------------------------------- OBJ
long obj_index(std::string_view s, long count, long line, const char* what) {
    long i = need_long(s, line, what);
    if (i == 0) fail(std::string(what) + " index 0 (OBJ indices start at 1)", line);
    if (i < 0 && count + i < 0)
        fail("relative " + std::string(what) + " index " + std::to_string(i) + " reaches before the first of " +
                 std::to_string(count) + " defined so far", line);
    return i > 0 ? i - 1 : count + i;
}

// An OBJ `f` record's corners (`v`, `v/vt`, `v//vn`, `v/vt/vn`, negative = relative) into poly
// and poly_uv; whether every corner has a texture coordinate (else poly_uv is empty).
bool parse_obj_face(const Tokens& tok, long num_vertices, long num_uvs, long ln, std::vector<long>& poly,
                    std::vector<long>& poly_uv) {
    poly.clear();
    poly_uv.clear();
    bool has_uv = true;
    for (size_t k = 1; k < tok.items.size(); ++k) {
        std::string_view t = tok.items[k];
        size_t slash = t.find('/');
        poly.push_back(obj_index(t.substr(0, slash), num_vertices, ln, "vertex"));
        std::string_view rest = slash == std::string_view::npos ? "" : t.substr(slash + 1);
        std::string_view vt = rest.substr(0, rest.find('/'));
        if (vt.empty()) {
            has_uv = false;
        } else {
            long u = obj_index(vt, num_uvs, ln, "texture coordinate");
            if (u < 0 || u >= num_uvs)
                fail("face references texture coordinate " + std::to_string(u + 1) + " but there are " +
                         std::to_string(num_uvs), ln);
            poly_uv.push_back(u);
        }
    }
    if (!has_uv) poly_uv.clear();
    return has_uv;
}

// The OBJ format's other keywords (normals, groups, materials, free-form geometry), read past.
bool is_obj_keyword(std::string_view key) {
    static constexpr std::string_view kKeys[] = {"vn", "vp", "g", "o", "s", "usemtl", "mtllib", "cstype", "deg",
                                                 "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole",
                                                 "scrv", "sp", "end", "con", "mg", "bevel", "c_interp", "d_interp",
                                                 "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech",
                                                 "call", "csh", "\x1a"};  // \x1a: a DOS end of file
    return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

MeshFile parse_obj(std::string_view text) {
    MeshFile out;
    std::vector<std::array<double, 3>> verts;
    std::vector<std::array<double, 2>> uvs;
    std::vector<long> vertex_lines;
    FaceBuilder faces;
    faces.index_base = 1;
    bool all_faces_have_uv = true;
    int ignored_elements = 0, unknown = 0;
    std::string first_unknown;
    LineReader reader{text};
    Tokens tok;
    std::string_view line;
    std::vector<long> poly, poly_uv;
    while (reader.next(line)) {
        tok.split(strip_comment(line));
        if (tok.items.empty()) continue;
        const std::string_view key = tok.items[0];
        const long ln = reader.number;
        if (key == "v") {
            if (tok.items.size() < 4) fail("vertex needs 3 coordinates", ln);
            verts.push_back({need_double(tok.items[1], ln, "x"), need_double(tok.items[2], ln, "y"),
                             need_double(tok.items[3], ln, "z")});
            vertex_lines.push_back(ln);
        } else if (key == "vt") {
            if (tok.items.size() < 3) fail("texture coordinate needs 2 values", ln);
            uvs.push_back({need_double(tok.items[1], ln, "u"), need_double(tok.items[2], ln, "v")});
        } else if (key == "f") {
            const bool has_uv = parse_obj_face(tok, long(verts.size()), long(uvs.size()), ln, poly, poly_uv);
            all_faces_have_uv = all_faces_have_uv && has_uv;
            faces.add(poly, poly_uv, long(verts.size()), ln);
        } else if (key == "l" || key == "p") {
            ++ignored_elements;
        } else if (!is_obj_keyword(key)) {
            if (unknown++ == 0) {
                std::string shown(key.substr(0, 20));  // printable, for a terminal
                for (char& c : shown) c = std::isprint(static_cast<unsigned char>(c)) || (c & 0x80) ? c : '?';
                first_unknown = "line " + std::to_string(ln) + " '" + shown + "'";
            }
        }
    }
    if (ignored_elements > 0)
        out.notes.push_back(std::to_string(ignored_elements) + " line/point elements ignored");
    // Said, not refused (OBJ readers skip what they do not know), so that "F 1 2 3" or a stray
    // byte order mark inside the file does not lose a face or a vertex unseen.
    if (unknown > 0)
        out.notes.push_back(std::to_string(unknown) + (unknown == 1 ? " line" : " lines") +
                            " with no OBJ keyword skipped (first: " + first_unknown + ")");
    const std::vector<std::array<int, 3>> uv_tris = finish(out, verts, faces, std::move(vertex_lines));
    if (all_faces_have_uv && !uvs.empty()) {
        out.UV.resize(uvs.size(), 2);
        for (size_t i = 0; i < uvs.size(); ++i) out.UV.row(i) << uvs[i][0], uvs[i][1];
        out.FUV.resize(Eigen::Index(uv_tris.size()), 3);
        for (size_t f = 0; f < uv_tris.size(); ++f)
            out.FUV.row(Eigen::Index(f)) << uv_tris[f][0], uv_tris[f][1], uv_tris[f][2];
    }
    return out;
}

// ---------------------------------------------------------------- OFF
MeshFile parse_off(std::string_view text) {
    MeshFile out;
    LineReader reader{text};
    Tokens tok;
    std::string_view line;
    auto next_tokens = [&]() {
        while (reader.next(line)) {
            tok.split(strip_comment(line));
            if (!tok.items.empty()) return true;
        }
        return false;
    };
    if (!next_tokens()) fail("empty file");
    std::string header(tok.items[0]);
    if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
        fail("missing OFF header (got " + quoted_excerpt(header) + ")", reader.number);
    const bool homogeneous = header.find('4') != std::string::npos;
    if (tok.items.size() > 1 && tok.items[1] == "BINARY") fail("binary OFF is not supported", reader.number);
    std::vector<std::string_view> counts(tok.items.begin() + 1, tok.items.end());
    if (counts.empty()) {
        if (!next_tokens()) fail("missing vertex/face counts", reader.number);
        counts = tok.items;
    }
    if (counts.size() < 2) fail("expected 'vertices faces edges' counts", reader.number);
    const long nv = need_long(counts[0], reader.number, "vertex count");
    const long nf = need_long(counts[1], reader.number, "face count");
    if (nv < 0 || nf < 0) fail("negative counts", reader.number);
    std::vector<std::array<double, 3>> verts;
    std::vector<long> vertex_lines;
    verts.reserve(size_t(std::min<long>(nv, long(text.size() / 6))));  // a vertex line has 6 bytes at least
    for (long i = 0; i < nv; ++i) {
        if (!next_tokens()) fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices", reader.number);
        if (tok.items.size() < (homogeneous ? 4u : 3u)) fail("vertex needs 3 coordinates", reader.number);
        const long ln = reader.number;
        std::array<double, 3> p{need_double(tok.items[0], ln, "x"), need_double(tok.items[1], ln, "y"),
                                need_double(tok.items[2], ln, "z")};
        if (homogeneous) {
            double w = need_double(tok.items[3], ln, "w");
            for (double& c : p) c /= w;
        }
        verts.push_back(p);
        vertex_lines.push_back(ln);
    }
    FaceBuilder faces;
    std::vector<long> poly;
    for (long f = 0; f < nf; ++f) {
        if (!next_tokens()) fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces", reader.number);
        const long ln = reader.number;
        long n = need_long(tok.items[0], ln, "corner count");
        if (n < 0 || long(tok.items.size()) < n + 1) fail("face lists fewer corners than it declares", ln);
        poly.clear();
        for (long k = 0; k < n; ++k) poly.push_back(need_long(tok.items[k + 1], ln, "vertex index"));
        faces.add(poly, {}, nv, ln);  // trailing tokens are face colours
    }
    if (next_tokens())
        out.notes.push_back("data after the " + std::to_string(nf) + (nf == 1 ? " face" : " faces") + " the header declares (from line " +
                            std::to_string(reader.number) + ") ignored");
    finish(out, verts, faces, std::move(vertex_lines));
    return out;
}

// ---------------------------------------------------------------- PLY
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

PlyType ply_type(std::string_view s, long line) {
    static const std::pair<const char*, PlyType> names[] = {
        {"char", PlyType::Int8},     {"int8", PlyType::Int8},      {"uchar", PlyType::UInt8},
        {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},    {"int16", PlyType::Int16},
        {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},  {"int", PlyType::Int32},
        {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64}};
    for (const auto& [name, type] : names)
        if (s == name) return type;
    fail("unknown PLY type '" + std::string(s) + "'", line);
}

size_t ply_size(PlyType t) {
    switch (t) {
        case PlyType::Int8: case PlyType::UInt8: return 1;
        case PlyType::Int16: case PlyType::UInt16: return 2;
        case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 0;
}

struct PlyProperty {
    std::string name;
    PlyType type;
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    long count;
    std::vector<PlyProperty> props;
};

// The values an integer type holds; lo > hi for the float types.
std::pair<double, double> ply_integer_range(PlyType t) {
    switch (t) {
        case PlyType::Int8: return {-128.0, 127.0};
        case PlyType::UInt8: return {0.0, 255.0};
        case PlyType::Int16: return {-32768.0, 32767.0};
        case PlyType::UInt16: return {0.0, 65535.0};
        case PlyType::Int32: return {-2147483648.0, 2147483647.0};
        case PlyType::UInt32: return {0.0, 4294967295.0};
        default: return {1.0, 0.0};
    }
}

// Reads scalar values from the body: ascii tokens or binary with either byte order.
struct PlyBody {
    std::string_view data;
    size_t pos = 0;
    bool ascii = true, big_endian = false;
    double read(PlyType t) {
        if (ascii) {
            while (pos < data.size() && is_space(data[pos])) ++pos;
            size_t end = pos;
            while (end < data.size() && !is_space(data[end])) ++end;
            if (end == pos) fail("file ends inside the data");
            const std::string_view token = data.substr(pos, end - pos);
            double v = need_double(token, 0, "PLY value");
            // An integer property takes integers in its type's range: "3.7" as an index had
            // become 3, a NaN or 1e300 one "vertex -9223372036854775808".
            if (const auto [lo, hi] = ply_integer_range(t); lo <= hi && !(v == std::floor(v) && v >= lo && v <= hi))
                fail("PLY integer property has '" + std::string(token) + "'");
            pos = end;
            return v;
        }
        size_t n = ply_size(t);
        if (pos + n > data.size()) fail("file ends inside the binary data");
        unsigned char b[8];
        std::memcpy(b, data.data() + pos, n);
        pos += n;
        if (big_endian) std::reverse(b, b + n);
        switch (t) {
            case PlyType::Int8: return double(static_cast<std::int8_t>(b[0]));
            case PlyType::UInt8: return double(b[0]);
            case PlyType::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
            case PlyType::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
            case PlyType::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
            case PlyType::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
            case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
            case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
        }
        return 0.0;
    }
};

// The header's elements; body gets the format and the data after end_header.
std::vector<PlyElement> parse_ply_header(std::string_view text, PlyBody& body) {
    LineReader reader{text};
    Tokens tok;
    std::string_view line;
    if (!reader.next(line) || line.substr(0, 3) != "ply") fail("missing 'ply' magic", 1);
    std::vector<PlyElement> elements;
    bool has_format = false, ended = false;
    while (!ended && reader.next(line)) {
        tok.split(line);
        if (tok.items.empty()) continue;
        const long ln = reader.number;
        const std::string_view key = tok.items[0];
        if (key == "end_header") {
            ended = true;
        } else if (key == "format" && tok.items.size() >= 2) {
            has_format = true;
            body.ascii = tok.items[1] == "ascii";
            body.big_endian = tok.items[1] == "binary_big_endian";
            if (!body.ascii && !body.big_endian && tok.items[1] != "binary_little_endian")
                fail("unknown PLY format '" + std::string(tok.items[1]) + "'", ln);
        } else if (key == "element" && tok.items.size() >= 3) {
            elements.push_back({std::string(tok.items[1]), need_long(tok.items[2], ln, "element count"), {}});
            if (elements.back().count < 0) fail("negative element count", ln);
        } else if (key == "property" && tok.items.size() >= 3) {
            if (elements.empty()) fail("property before any element", ln);
            PlyProperty p;
            if (tok.items[1] == "list") {
                if (tok.items.size() < 5) fail("incomplete list property", ln);
                p = {std::string(tok.items[4]), ply_type(tok.items[3], ln), true, ply_type(tok.items[2], ln)};
            } else {
                p = {std::string(tok.items[2]), ply_type(tok.items[1], ln)};
            }
            elements.back().props.push_back(p);
        }
    }
    if (!has_format) fail("PLY header has no format line");
    if (!ended) fail("PLY header has no end_header");
    body.data = text.substr(std::min(reader.pos, text.size()));
    return elements;
}

// One element's records: vertices' x, y, z into verts, faces' vertex_indices into faces (nv:
// the header's vertex count, as the face element may come first); other data is read past.
void read_ply_element(const PlyElement& el, long nv, PlyBody& body, std::vector<std::array<double, 3>>& verts,
                      FaceBuilder& faces) {
    const bool is_vertex = el.name == "vertex", is_face = el.name == "face";
    int xyz[3] = {-1, -1, -1};
    for (size_t k = 0; k < el.props.size(); ++k)
        for (int c = 0; c < 3; ++c)
            if (el.props[k].name == std::string(1, char('x' + c))) xyz[c] = int(k);
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) fail("vertex element lacks x, y or z");
    std::vector<long> poly;
    for (long i = 0; i < el.count; ++i) {
        std::array<double, 3> p{0, 0, 0};
        bool got_face = false;
        for (size_t k = 0; k < el.props.size(); ++k) {
            const PlyProperty& pr = el.props[k];
            if (!pr.is_list) {
                const double v = body.read(pr.type);
                for (int c = 0; c < 3; ++c)
                    if (int(k) == xyz[c]) p[c] = v;
                continue;
            }
            const long n = long(body.read(pr.count_type));
            if (n < 0 || n > 1000000) fail("implausible list length " + std::to_string(n));
            const bool indices = is_face && (pr.name == "vertex_indices" || pr.name == "vertex_index");
            if (indices) poly.clear();
            for (long j = 0; j < n; ++j) {
                const double v = body.read(pr.type);
                if (indices && !(v == std::floor(v) && std::abs(v) < 2147483648.0))  // float-typed indices
                    fail("face index " + std::to_string(v) + " is not a vertex number");
                if (indices) poly.push_back(long(v));
            }
            got_face = got_face || indices;
        }
        if (is_vertex) verts.push_back(p);
        if (got_face) faces.add(poly, {}, nv, 0);
    }
}

MeshFile parse_ply(std::string_view text) {
    PlyBody body;
    const std::vector<PlyElement> elements = parse_ply_header(text, body);
    std::vector<std::array<double, 3>> verts;
    FaceBuilder faces;
    long nv = 0;
    for (const PlyElement& el : elements)
        if (el.name == "vertex") nv = el.count;
    for (const PlyElement& el : elements)
        if (!el.props.empty())  // no data at all, whatever its count (1e12 had looped for ever)
            read_ply_element(el, nv, body, verts, faces);
    MeshFile out;
    finish(out, verts, faces);
    return out;
}

// ---------------------------------------------------------------- STL

MeshFile parse_stl_binary(std::string_view text) {
    std::uint32_t n;
    std::memcpy(&n, text.data() + 80, 4);
    PositionWelder weld;
    FaceBuilder faces;
    std::vector<long> tri(3);
    for (std::uint32_t f = 0; f < n; ++f) {
        const char* rec = text.data() + 84 + 50 * size_t(f) + 12;  // skip the normal
        for (int c = 0; c < 3; ++c) {
            float xyz[3];
            std::memcpy(xyz, rec + 12 * c, 12);
            tri[c] = weld.add({xyz[0], xyz[1], xyz[2]});
        }
        faces.add(tri, {}, long(weld.positions().size()), 0);
    }
    MeshFile out;
    finish(out, weld.positions(), faces);
    return out;
}


// Keywords in any case (exporters write FACET NORMAL); a line that is none of them is an error,
// but after an endsolid anything may follow (a DOS ^Z, another solid).
MeshFile parse_stl_ascii(std::string_view text) {
    LineReader reader{text};
    Tokens tok;
    std::string_view line;
    PositionWelder weld;
    FaceBuilder faces;
    std::vector<long> poly;
    bool in_loop = false, ended = false;
    long loop_line = 0;  // the facet's line, for messages about it
    while (reader.next(line)) {
        tok.split(line);
        if (tok.items.empty()) continue;
        const long ln = reader.number;
        const std::string word = lowered(tok.items[0]);
        if (word == "endsolid") ended = true;
        if (word == "facet" || word == "outer" || word == "solid") ended = false;
        if (word == "facet") loop_line = ln;
        if (word == "outer") {
            if (in_loop) fail("'outer loop' inside a loop (its endloop missing)", ln);
            in_loop = true;
            poly.clear();
        } else if (in_loop && (word == "endfacet" || word == "facet" || word == "endsolid")) {
            fail("'" + word + "' inside a loop (its endloop missing)", ln);  // the facet had been dropped
        } else if (word == "vertex") {
            if (!in_loop || tok.items.size() < 4) fail("misplaced or incomplete vertex", ln);
            poly.push_back(weld.add({need_double(tok.items[1], ln, "x"), need_double(tok.items[2], ln, "y"),
                                     need_double(tok.items[3], ln, "z")}));
        } else if (word == "endloop") {
            if (!in_loop) fail("endloop without outer loop", ln);
            in_loop = false;
            faces.add(poly, {}, long(weld.positions().size()), loop_line > 0 ? loop_line : ln);
        } else if (!ended && word != "solid" && word != "facet" && word != "endfacet" && word != "endsolid") {
            fail("'" + std::string(tok.items[0].substr(0, 40)) + "' is no ASCII STL keyword", ln);
        }
    }
    if (in_loop) fail("file ends inside a facet", reader.number);
    // Cut after a whole facet, it had loaded as part of the mesh without a word.
    if (!ended) fail("file ends without 'endsolid' (truncated?)", reader.number);
    MeshFile out;
    finish(out, weld.positions(), faces);
    return out;
}

MeshFile parse_stl(std::string_view text) {
    if (text.size() >= 84) {
        std::uint32_t n;
        std::memcpy(&n, text.data() + 80, 4);
        if (text.size() == 84 + 50 * std::uint64_t(n)) return parse_stl_binary(text);
    }
    text = without_bom(text);
    if (lowered(text.substr(0, 5)) == "solid") return parse_stl_ascii(text);
    fail("neither ascii STL ('solid ...') nor binary STL of consistent size");
}

}  // namespace

std::string_view without_bom(std::string_view text) {
    return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

bool is_mesh_extension(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl";
}

MeshFile read_mesh_from_string(const std::string& name, const std::string& content) {
    const std::string ext = lower_extension(name);
    if (!is_mesh_extension(name))
        throw IoError(name + ": unknown mesh extension '" + ext + "' (expected .obj, .off, .ply or .stl)");
    if (content.empty()) throw IoError(name + ": file is empty");
    try {
        // A UTF-8 byte order mark (Windows editors) had made an OBJ's first line unknown, and
        // every face then pointed one vertex on.
        if (ext == ".obj") return parse_obj(without_bom(content));
        if (ext == ".off") return parse_off(without_bom(content));
        if (ext == ".ply") return parse_ply(without_bom(content));
        return parse_stl(content);  // binary first: its 80-byte header may start with anything
    } catch (const ParseError& e) {
        std::string where = e.line > 0 ? " (line " + std::to_string(e.line) + ")" : "";
        throw IoError(name + ": " + e.what + where);
    }
}

std::string lower_extension(const std::string& path) {
    auto dot = path.find_last_of('.');
    auto slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    return lowered(std::string_view(path).substr(dot));
}

std::string lowered(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

MeshFile read_mesh(const std::string& path) {
    if (!is_mesh_extension(path))
        throw IoError(path + ": unknown mesh extension '" + lower_extension(path) +
                      "' (expected .obj, .off, .ply or .stl)");
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) throw IoError(path + ": is a directory, not a mesh file");
    // A device never ends (a link to /dev/zero had read as "file is empty"); pipes do.
    if (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status))
        throw IoError(path + ": is a device, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open file (missing or unreadable)");
    // One read into a buffer of the file's size (a stringstream copied 68 MB twice).
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    std::string content;
    if (size >= 0 && in) {
        content.resize(size_t(size));
        in.read(content.data(), size);
        if (in.gcount() != size) throw IoError(path + ": read error");
    } else {  // not seekable (a pipe)
        in.clear();
        std::ostringstream buffer;
        buffer << in.rdbuf();
        content = buffer.str();
    }
    if (in.bad()) throw IoError(path + ": read error");
    return read_mesh_from_string(path, content);
}

}  // namespace bfree
