#include "app/viewer/heatmap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bfree::viewer {

std::string quantity_label(ColorMode mode, const ValueRange& range) {
    const std::string scale = range.log ? ", log scale" : "";
    switch (mode) {
        case ColorMode::QC: return "QC = s1/s2" + scale;
        case ColorMode::Area: return "log area ratio UV/3D";
        case ColorMode::Angle: return "angle error (deg)";
        default: return "";
    }
}

std::vector<float> decade_ticks(const ValueRange& range) {
    std::vector<float> out;
    if (!range.log || !(range.lo > 0.0f) || !(range.hi > range.lo)) return out;
    for (int e = int(std::floor(std::log10(range.lo))) + 1; std::pow(10.0f, float(e)) < range.hi; ++e)
        out.push_back(std::pow(10.0f, float(e)));
    return out;
}

std::vector<float> face_values(const FaceDistortion& d, ColorMode mode) {
    const int n = int(d.qc.size());
    std::vector<float> out(n, 0.0f);
    for (int f = 0; f < n; ++f) {
        if (mode == ColorMode::QC) out[f] = float(d.qc[f]);
        else if (mode == ColorMode::Area) out[f] = float(d.log_area[f]);
        else if (mode == ColorMode::Angle) out[f] = float(d.angle_err_deg.row(f).mean());
    }
    return out;
}

HeatmapRanges compute_ranges(const Document& doc) {
    HeatmapRanges r;
    for (auto& mode : r.automatic) mode.fill(ValueRange{0.0f, 0.0f});  // empty until the stage is done
    r.qc_log.fill(ValueRange{0.0f, 0.0f, true});  // (a {0, 1} one had made a shared log range start at 0)
    for (int k = 0; k < kNumStages; ++k) {
        if (doc.records[k].state != StageState::Done) continue;
        // The exports' ranges (app/io/heatmap.h), so a baked map matches its pane.
        const DistortionSummary& m = doc.records[k].result.metrics;
        for (const auto& [mode, kind] : {std::pair{ColorMode::QC, Heatmap::Qc}, std::pair{ColorMode::Area, Heatmap::Area}}) {
            const HeatmapScale scale = heatmap_scale(kind, m);
            r.automatic[int(mode)][k] = {float(scale.lo), float(scale.hi)};
        }
        const FaceDistortion& d = doc.distortion[k];
        const std::vector<float> angle = face_values(d, ColorMode::Angle);
        Eigen::VectorXd values(angle.size());
        std::vector<char> mask(angle.size());
        for (size_t f = 0; f < angle.size(); ++f) {
            values[f] = angle[f];
            mask[f] = d.degenerate[f] ? 0 : 1;
        }
        const double p95 = angle.empty() ? 1.0 : weighted_percentile(values, d.area3, mask, 0.95);
        r.automatic[int(ColorMode::Angle)][k] = {0.0f, std::max(float(p95), 0.1f)};
        // Up to the true maximum (flips excluded, as in qc_max): nothing is clamped on a log scale.
        // (As a float: a finite double past 3.4e38 would be inf.)
        const float top = float(m.qc_max);
        r.qc_log[k] = {1.0f, std::isfinite(top) ? std::max(top, 1.01f) : std::numeric_limits<float>::max(), true};
    }
    return r;
}

ValueRange own_range(const ViewState& view, const HeatmapRanges& ranges, Stage stage) {
    const bool log = view.qc_log && view.color == ColorMode::QC;
    return log ? ranges.qc_log[int(stage)] : ranges.automatic[int(view.color)][int(stage)];
}

ValueRange shown_range(const ViewState& view, const HeatmapRanges& ranges, Stage stage) {
    const bool log = view.qc_log && view.color == ColorMode::QC;
    if (view.manual_range) {
        ValueRange r = view.manual;
        r.log = log && r.lo > 0.0f;  // a typed range from 0 stays linear
        return r;
    }
    const ValueRange own = own_range(view, ranges, stage);
    if (!view.lock_range) return own.hi > own.lo ? own : ValueRange{};
    // Locked: the union over the stages on screen that have a map, so equal colours mean equal
    // values (a pane without one had pulled QC's lower end from 1 down to 0).
    ValueRange r{0.0f, 0.0f, log};
    for (int p = 0; p < view.pane_count; ++p) {
        const ValueRange q = own_range(view, ranges, view.panes[p].stage);
        if (q.hi <= q.lo) continue;
        if (r.hi <= r.lo) r = q;
        r.lo = std::min(r.lo, q.lo);
        r.hi = std::max(r.hi, q.hi);
    }
    return r.hi > r.lo ? r : ValueRange{};
}

render::Colormap colormap_of(ColorMode mode) {
    return mode == ColorMode::Area ? render::Colormap::Diverging : render::Colormap::Viridis;
}

float colorbar_position(float v, const ValueRange& range) {
    if (!(range.hi > range.lo) || !std::isfinite(v)) return 1.0f;
    const float t = range.log && range.lo > 0.0f ? (v > 0.0f ? std::log(v / range.lo) / std::log(range.hi / range.lo) : 0.0f)
                                                  : (v - range.lo) / (range.hi - range.lo);
    return std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;  // always an index into the histogram's bins
}

std::vector<glm::vec4> face_rgba(const Document& doc, Stage stage, ColorMode mode, const ValueRange& range) {
    const FaceDistortion& d = doc.distortion[int(stage)];
    const int faces = doc.disk.mesh.num_faces();
    std::vector<glm::vec4> out(size_t(faces), glm::vec4(0.8f, 0.8f, 0.8f, 0.0f));
    if (int(d.qc.size()) != faces) return out;
    const std::vector<float> values = face_values(d, mode);
    const render::Colormap map = colormap_of(mode);
    for (int f = 0; f < faces; ++f) {
        if (d.flipped[f]) out[f] = glm::vec4(render::kFlipColor, 1.0f);
        else if (d.degenerate[f]) out[f] = glm::vec4(render::kDegenerateColor, 1.0f);
        else if (mode != ColorMode::Checker)
            out[f] = glm::vec4(render::colormap(map, colorbar_position(values[f], range)), 0.0f);
    }
    return out;
}

}  // namespace bfree::viewer

namespace bfree::viewer {

FaceSequenceCurves face_sequence_curves(const Document& doc, int buckets) {
    FaceSequenceCurves out;
    for (int k = 0; k < kNumStages; ++k) {
        const FaceDistortion& d = doc.distortion[k];
        const int faces = int(d.qc.size());
        if (doc.records[k].state != StageState::Done || faces == 0) continue;
        const int n = std::min(buckets, faces);
        out.area_ratio[k].assign(n, 0.0f);
        out.angle_ratio[k].assign(n, 0.0f);
        std::vector<int> count(n, 0);
        for (int f = 0; f < faces; ++f) {
            if (d.degenerate[f]) continue;
            const int b = int(int64_t(f) * n / faces);
            out.area_ratio[k][b] += float(std::exp(d.log_area[f]));
            out.angle_ratio[k][b] += float(d.angle_ratio.row(f).maxCoeff());  // the most opened corner
            ++count[b];
        }
        for (int b = 0; b < n; ++b) {
            if (count[b] == 0) continue;
            out.area_ratio[k][b] /= float(count[b]);
            out.angle_ratio[k][b] /= float(count[b]);
        }
    }
    return out;
}

}  // namespace bfree::viewer
