#include "app/io/heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace bfree {

namespace {

double face_value(const FaceDistortion& d, Heatmap kind, int f) {
    return kind == Heatmap::Area ? d.log_area[f] : d.qc[f];
}

}  // namespace

const char* heatmap_name(Heatmap heatmap) {
    switch (heatmap) {
        case Heatmap::Qc:
            return "qc";
        case Heatmap::Area:
            return "area";
        default:
            return "none";
    }
}

std::optional<Heatmap> heatmap_from_name(const std::string& name) {
    for (Heatmap h : {Heatmap::None, Heatmap::Qc, Heatmap::Area})
        if (name == heatmap_name(h)) return h;
    return std::nullopt;
}

HeatmapScale heatmap_scale(Heatmap kind, const DistortionSummary& s) {
    HeatmapScale scale;
    scale.kind = kind;
    // A perfectly conformal or area-keeping map still needs a range: [1, 1.01], [-0.01, 0.01].
    if (kind == Heatmap::Area) {
        const double r = std::max(s.area_log_abs_p95, 0.01);
        scale.lo = -r;
        scale.hi = r;
    } else {
        scale.lo = 1.0;
        scale.hi = std::max(s.qc_p95, 1.01);
    }
    return scale;
}

Eigen::Vector3d heat_color(const HeatmapScale& scale, double value) {
    const float t = float((value - scale.lo) / (scale.hi - scale.lo));
    const Rgb c = scale.kind == Heatmap::Area ? diverging(t) : viridis(t);
    return {c[0], c[1], c[2]};
}

RowMatrix3d face_heat_colors(const FaceDistortion& d, const HeatmapScale& scale) {
    const int nf = int(d.qc.size());
    RowMatrix3d colors(nf, 3);
    for (int f = 0; f < nf; ++f) {
        if (d.flipped[f])
            colors.row(f) = kFlippedColor.transpose();
        else if (d.degenerate[f])
            colors.row(f) = kDegenerateColor.transpose();
        else
            colors.row(f) = heat_color(scale, face_value(d, scale.kind, f)).transpose();
    }
    return colors;
}

RowMatrix3d vertex_heat_colors(const RowMatrix3i& F, int num_vertices, const FaceDistortion& d,
                               const HeatmapScale& scale) {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(num_vertices), weight = Eigen::VectorXd::Zero(num_vertices);
    std::vector<char> flipped(num_vertices, 0);
    for (int f = 0; f < F.rows(); ++f) {
        if (d.degenerate[f]) continue;
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            sum[v] += d.area3[f] * face_value(d, scale.kind, f);
            weight[v] += d.area3[f];
            if (d.flipped[f]) flipped[v] = 1;
        }
    }
    RowMatrix3d colors(num_vertices, 3);
    for (int v = 0; v < num_vertices; ++v) {
        if (flipped[v])
            colors.row(v) = kFlippedColor.transpose();
        else if (weight[v] <= 0)
            colors.row(v) = kDegenerateColor.transpose();
        else
            colors.row(v) = heat_color(scale, sum[v] / weight[v]).transpose();
    }
    return colors;
}

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

}  // namespace bfree
