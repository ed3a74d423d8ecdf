#include "app/io/heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace bfree {

namespace {

// matplotlib's viridis sampled at equal steps (the last step is where it turns yellow).
constexpr std::array<std::array<double, 3>, 10> kViridis = {{{0.267004, 0.004874, 0.329415},
                                                             {0.282327, 0.140926, 0.457517},
                                                             {0.253935, 0.265254, 0.529983},
                                                             {0.206756, 0.371758, 0.553117},
                                                             {0.163625, 0.471133, 0.558148},
                                                             {0.127568, 0.566949, 0.550556},
                                                             {0.134692, 0.658636, 0.517649},
                                                             {0.266941, 0.748751, 0.440573},
                                                             {0.555000, 0.830000, 0.270000},
                                                             {0.993248, 0.906157, 0.143936}}};
// Moreland's cool-warm end points around a light grey centre.
constexpr std::array<std::array<double, 3>, 3> kCoolWarm = {
    {{0.230, 0.299, 0.754}, {0.865, 0.865, 0.865}, {0.706, 0.016, 0.150}}};

template <size_t N>
Eigen::Vector3d sample(const std::array<std::array<double, 3>, N>& table, double t) {
    const double x = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * double(N - 1);
    const size_t i = std::min(size_t(x), N - 2);
    const double w = x - double(i);
    Eigen::Vector3d c;
    for (int k = 0; k < 3; ++k) c[k] = (1 - w) * table[i][k] + w * table[i + 1][k];
    return c;
}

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
    if (kind == Heatmap::Area) {
        const double r = s.area_log_abs_p95 > 1e-12 ? s.area_log_abs_p95 : 1.0;
        scale.lo = -r;
        scale.hi = r;
    } else {
        scale.lo = 1.0;
        // A perfectly conformal map still needs a non-empty range.
        scale.hi = s.qc_p95 > 1.0 + 1e-9 ? s.qc_p95 : 1.0 + 1e-3;
    }
    return scale;
}

Eigen::Vector3d heat_color(const HeatmapScale& scale, double value) {
    const double t = (value - scale.lo) / (scale.hi - scale.lo);
    return scale.kind == Heatmap::Area ? sample(kCoolWarm, t) : sample(kViridis, t);
}

RowMatrix3d face_heat_colors(const FaceDistortion& d, const HeatmapScale& scale) {
    const int nf = int(d.qc.size());
    RowMatrix3d colors(nf, 3);
    for (int f = 0; f < nf; ++f) {
        if (d.degenerate[f])
            colors.row(f) = kDegenerateColor.transpose();
        else if (d.flipped[f])
            colors.row(f) = kFlippedColor.transpose();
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
