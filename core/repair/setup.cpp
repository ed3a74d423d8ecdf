#include "core/repair/setup.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/metrics/boundary_intersections.h"

namespace bfree::repair_detail {

DistortionSummary summary_on(FaceDistortion fd, const std::vector<char>& mask) {
    for (size_t f = 0; f < mask.size(); ++f)
        if (!mask[f]) fd.degenerate[f] = 1;
    return summarize(fd, 0);
}

Check check(const Setup& in, const RowMatrix2d& UV) {
    FaceDistortion fd = face_distortion(in.mesh.V, in.mesh.F, UV, in.mesh.F, Measure::NoAngles);
    StageDiagnostics faults = diagnose(fd, boundary_self_intersections(in.boundary.loops, in.boundary.faces, UV));
    return {std::move(faults), summary_on(std::move(fd), in.kept)};
}

std::string blown_up(const Setup& in, const DistortionSummary& s, bool with_qc) {
    std::ostringstream why;
    if (s.area_log_abs_mean > std::max(2.0 * in.kept_area, in.kept_area + 0.5))
        why << "area_log_abs_mean " << in.kept_area << " -> " << s.area_log_abs_mean;
    else if (with_qc && s.qc_mean > std::max(2.0 * in.kept_qc, in.kept_qc + 1.0))
        why << "qc_mean " << in.kept_qc << " -> " << s.qc_mean;
    return why.str();
}

bool within_bar(const Setup& in, const DistortionSummary& s) {
    DistortionSummary input;
    input.qc_mean = in.kept_qc;
    input.area_log_abs_mean = in.kept_area;
    return bfree::within_bar(s, input);
}

std::string seconds_text(double s) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << s << " s";
    return o.str();
}

}  // namespace bfree::repair_detail
