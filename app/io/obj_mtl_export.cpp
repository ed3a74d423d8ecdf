#include "app/io/obj_mtl_export.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <charconv>
#include <cstring>
#include <future>
#include <cstdio>
#include <sstream>

#include "app/io/checker_texture.h"
#include "app/io/file_set.h"
#include "app/io/json_text.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree {

namespace {

constexpr const char* kMaterial = "bfree_checker";

void comment_lines(std::string& out, const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) out += "# " + line + "\n";
}

// Number formatting with std::to_chars: the shortest form that reads back to the same double
// (snprintf's %.17g took 2.7 s for a 1.25M-face OBJ).
class LineWriter {
  public:
    explicit LineWriter(std::string& out) : out_(out) {}
    void text(const char* s) { out_ += s; }
    void number(double v) {
        char* end = std::to_chars(buf_, buf_ + sizeof buf_, v).ptr;
        out_.push_back(' ');
        out_.append(buf_, end);
    }
    void number(double v, int precision) {
        char* end = std::to_chars(buf_, buf_ + sizeof buf_, v, std::chars_format::general, precision).ptr;
        out_.push_back(' ');
        out_.append(buf_, end);
    }
    void integer(int v) { out_.append(buf_, std::to_chars(buf_, buf_ + sizeof buf_, v).ptr); }
    void end_line() { out_.push_back('\n'); }

  private:
    std::string& out_;
    char buf_[64];
};

// Appends the "key ..." lines of rows [begin, end) of M.
template <class Matrix>
void row_range(std::string& out, const char* key, const Matrix& M, const RowMatrix3d* colors, Eigen::Index begin,
               Eigen::Index end) {
    LineWriter w(out);
    for (Eigen::Index i = begin; i < end; ++i) {
        w.text(key);
        for (Eigen::Index j = 0; j < M.cols(); ++j) w.number(M(i, j));
        if (colors)
            for (int c = 0; c < 3; ++c) w.number((*colors)(i, c), 6);
        w.end_line();
    }
}

// Appends the lines of items [0, n) that write(begin, end, text) formats, the second half on
// another thread (a 1.25M-face OBJ is 180 MB of text); the halves join in order, so the text
// is the same as from one thread.
// `line_bytes` (a generous line length) sizes both strings once: a reallocation of the 180 MB
// text would fault in fresh pages for all of it again.
template <class Write>
void append_in_halves(std::string& out, Eigen::Index n, size_t line_bytes, const Write& write) {
    if (out.capacity() < out.size() + size_t(n) * line_bytes) out.reserve(out.size() + size_t(n) * line_bytes);
    if (n < 50000) return write(0, n, out);
    std::string second;
    second.reserve(size_t(n - n / 2) * line_bytes);
    auto later = std::async(std::launch::async, [&] { write(n / 2, n, second); });
    write(0, n / 2, out);
    later.get();
    out += second;
}

// Appends "key x y [z] [r g b]" lines.
template <class Matrix>
void rows(std::string& out, const char* key, const Matrix& M, const RowMatrix3d* colors = nullptr) {
    // A shortest double is at most 24 characters; colours at most 13 with 6 digits.
    const size_t line_bytes = std::strlen(key) + 2 + size_t(M.cols()) * 25 + (colors ? 3 * 14 : 0);
    append_in_halves(out, M.rows(), line_bytes, [&](Eigen::Index begin, Eigen::Index end, std::string& text) {
        row_range(text, key, M, colors, begin, end);
    });
}

std::string obj_text(const ExportInput& in, const ExportOptions& o, const std::string& mtl_name) {
    const StageMap& map = in.maps.at(0);
    std::string out;
    // About 70 bytes per v/vn line, 45 per vt line, 40 per face.
    // Worst-case line lengths (as the blocks below assume): one allocation, and the pages that
    // stay unwritten are never touched.
    out.reserve(size_t(in.original.num_vertices()) * (78 + 79 + 42) + size_t(map.UV.rows()) * 53 +
                size_t(in.original.num_faces()) * 101 + 4096);
    // vt in [0,1]^2, as a UV editor expects them (in the map's own units, 1e6-scaled nefertiti's
    // had sat millions of units off the texture's tile); the comment gives those units back.
    const UvFrame frame = unit_frame(map.UV);
    char units[160];
    std::snprintf(units, sizeof units, "\nvt are the map moved into [0,1]^2, its aspect kept: map = vt / %.17g + (%.17g, %.17g)",
                  frame.scale, frame.offset[0], frame.offset[1]);
    comment_lines(out, "bfree " + map.name + " map of " + in.source + "\noptions: " + json_text(in.options) + units);
    out += "mtllib " + mtl_name + "\n";
    RowMatrix3d colors;
    if (o.heatmap != Heatmap::None) {
        // Per original vertex: seam copies share one `v` line, so the colour averages both sides.
        const FaceDistortion d = map_distortion(in, 0);
        colors =
            vertex_heat_colors(in.original.F, in.original.num_vertices(), d, heatmap_scale(o.heatmap, map.metrics));
        comment_lines(out, std::string("vertex colours: ") + heatmap_scale(o.heatmap, map.metrics).quantity() +
                               " heatmap, magenta = flipped");
    }
    rows(out, "v", in.original.V, colors.rows() ? &colors : nullptr);
    rows(out, "vn", vertex_normals(in.original));
    rows(out, "vt", to_unit(map.UV, frame));
    out += std::string("usemtl ") + kMaterial + "\n";
    // "f a/b/a c/d/c e/f/e": at most 3 * (3 * 10 + 3) + 2 characters.
    append_in_halves(out, in.original.num_faces(), 101, [&](Eigen::Index begin, Eigen::Index end, std::string& text) {
        LineWriter w(text);
        for (Eigen::Index f = begin; f < end; ++f) {
            w.text("f");
            for (int k = 0; k < 3; ++k) {
                const int v = in.original.F(f, k) + 1;
                w.text(" ");
                w.integer(v);
                w.text("/");
                w.integer(in.disk.mesh.F(f, k) + 1);
                w.text("/");
                w.integer(v);
            }
            w.end_line();
        }
    });
    return out;
}

std::string mtl_text(const std::string& png_name) {
    return std::string("# bfree checker material\nnewmtl ") + kMaterial + "\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 1\nmap_Kd " +
           png_name + "\n";
}

}  // namespace

ObjFiles obj_files(const ExportInput& in, const ExportOptions& o, const std::string& mtl_name,
                   const std::string& png_name) {
    check_export_options(o);
    if (in.maps.empty()) throw InvalidInputError("export_obj: no map to export");
    if (in.original.num_faces() != in.disk.mesh.num_faces())
        throw InvalidInputError("export_obj: the cut mesh has other faces than the mesh as read");
    // The texture is compressed on another thread while the OBJ text is formatted.
    auto png = std::async(std::launch::async, [&o] { return encode_png(checker_texture(o.texture_size, o.checkers)); });
    std::string obj = obj_text(in, o, mtl_name);
    return {std::move(obj), mtl_text(png_name), png.get()};
}

std::string obj_side_file(const std::string& obj_path, const std::string& ext) {
    std::string name = std::filesystem::path(replace_extension(obj_path, ext)).filename().string();
    std::replace_if(name.begin(), name.end(), [](unsigned char c) { return std::isspace(c); }, '_');
    return (std::filesystem::path(obj_path).parent_path() / name).string();
}

void export_obj(const ExportInput& in, const ExportOptions& o, const std::string& path) {
    if (lower_extension(path) != ".obj") throw IoError(path + ": unknown OBJ extension (expected .obj)");
    const std::string mtl = obj_side_file(path, ".mtl"), png = obj_side_file(path, ".png");
    ObjFiles files = obj_files(in, o, file_name_of(mtl), file_name_of(png));
    // Moved into the vector: an initializer list would copy the (large) OBJ text.
    std::vector<FilePart> parts(3);
    parts[0] = {mtl, std::move(files.mtl)};
    parts[1] = {png, std::move(files.png)};
    parts[2] = {path, std::move(files.obj)};
    write_files_atomic(parts);
}

}  // namespace bfree
