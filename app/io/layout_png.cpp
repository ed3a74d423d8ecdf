#include "app/io/layout_png.h"

#include <algorithm>
#include <cmath>

#include "app/io/atomic_file.h"
#include "core/error.h"
#include "core/mesh/topology.h"

namespace bfree {

namespace {

const Eigen::Vector3d kBackground(1.0, 1.0, 1.0);
const Eigen::Vector3d kFaceFill(0.80, 0.86, 0.95);
const Eigen::Vector3d kEdge(0.25, 0.30, 0.40);
const Eigen::Vector3d kBoundary(0.0, 0.0, 0.0);

// Pixel coordinates of every vertex: the unit square inset by a small margin, v up, and the
// layout centred in it (the unit square starts at its corner: a wide map sat at the bottom).
RowMatrix2d to_pixels(const RowMatrix2d& UV, int size) {
    const double margin = std::max(2.0, 0.02 * size), span = size - 2 * margin;
    RowMatrix2d P = to_unit(UV, unit_frame(UV));
    if (P.rows() > 0) {
        const Eigen::RowVector2d centring = 0.5 * (Eigen::RowVector2d::Ones() - P.colwise().maxCoeff() - P.colwise().minCoeff());
        P.rowwise() += centring;
    }
    P.col(0) = (margin + span * P.col(0).array()).matrix();
    P.col(1) = (margin + span * (1.0 - P.col(1).array())).matrix();
    return P;
}

double edge_fn(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, double x, double y) {
    return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
}

// Pixel centres inside the triangle (either orientation: flipped faces are drawn too).
void fill_triangle(RgbImage& img, const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c,
                   const Eigen::Vector3d& color) {
    const double area = edge_fn(a, b, c[0], c[1]);
    if (!(std::abs(area) > 0)) return;
    const int x0 = std::max(0, int(std::floor(std::min({a[0], b[0], c[0]})))),
              x1 = std::min(img.width - 1, int(std::ceil(std::max({a[0], b[0], c[0]})))),
              y0 = std::max(0, int(std::floor(std::min({a[1], b[1], c[1]})))),
              y1 = std::min(img.height - 1, int(std::ceil(std::max({a[1], b[1], c[1]}))));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const double w0 = edge_fn(b, c, px, py) / area, w1 = edge_fn(c, a, px, py) / area,
                         w2 = edge_fn(a, b, px, py) / area;
            if (w0 >= 0 && w1 >= 0 && w2 >= 0) img.set(x, y, color);
        }
}

// A line `width` pixels wide, sampled every half pixel.
void draw_line(RgbImage& img, const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::Vector3d& color,
               double alpha, int width) {
    const int steps = std::max(1, int(std::ceil(2.0 * (b - a).norm())));
    for (int s = 0; s <= steps; ++s) {
        const Eigen::RowVector2d p = a + (b - a) * (double(s) / steps);
        for (int dy = 0; dy < width; ++dy)
            for (int dx = 0; dx < width; ++dx)
                img.blend(int(p[0]) + dx - width / 2, int(p[1]) + dy - width / 2, color, alpha);
    }
}

}  // namespace

RgbImage layout_image(const ExportInput& in, int size, Heatmap heatmap) {
    if (in.maps.empty()) throw InvalidInputError("layout_image: no map to draw");
    if (size < 8 || size > 8192)
        throw InvalidInputError("layout_image: size must be 8..8192, got " + std::to_string(size));
    const Mesh& m = in.disk.mesh;
    const RowMatrix2d P = to_pixels(in.maps[0].UV, size);
    const FaceDistortion d = map_distortion(in, 0);
    const RowMatrix3d colors =
        heatmap == Heatmap::None ? RowMatrix3d() : face_heat_colors(d, heatmap_scale(heatmap, in.maps[0].metrics));
    RgbImage img(size, size, kBackground);
    for (int f = 0; f < m.num_faces(); ++f) {
        const Eigen::Vector3d c = d.flipped[f]               ? kFlippedColor
                                  : heatmap == Heatmap::None ? kFaceFill
                                                             : Eigen::Vector3d(colors.row(f));
        fill_triangle(img, P.row(m.F(f, 0)), P.row(m.F(f, 1)), P.row(m.F(f, 2)), c);
    }
    const EdgeIncidence inc = edge_incidence(m.F);
    double mean_length = 0;
    for (Eigen::Index e = 0; e < inc.E.rows(); ++e) mean_length += (P.row(inc.E(e, 0)) - P.row(inc.E(e, 1))).norm();
    mean_length /= std::max<Eigen::Index>(1, inc.E.rows());
    // Edges only a pixel or two long would paint the faces over: fade them with their density.
    const double edge_alpha = 0.4 * std::min(1.0, mean_length / 6.0);
    for (Eigen::Index e = 0; e < inc.E.rows(); ++e)
        if (inc.face_count[e] != 1) draw_line(img, P.row(inc.E(e, 0)), P.row(inc.E(e, 1)), kEdge, edge_alpha, 1);
    for (Eigen::Index e = 0; e < inc.E.rows(); ++e)
        if (inc.face_count[e] == 1) draw_line(img, P.row(inc.E(e, 0)), P.row(inc.E(e, 1)), kBoundary, 1.0, 2);
    return img;
}

void export_layout_png(const ExportInput& in, const ExportOptions& o, const std::string& path) {
    const std::string png = encode_png(layout_image(in, o.texture_size, o.heatmap));
    write_file_atomic(path, [&](std::ostream& out) { out.write(png.data(), std::streamsize(png.size())); });
}

}  // namespace bfree
