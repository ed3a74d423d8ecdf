#include "app/io/face_csv.h"

#include <cmath>
#include <cstdio>

#include "app/io/atomic_file.h"

namespace bfree {

namespace {

// ",value" with 9 significant digits, or "," alone for a value that is not finite.
int put_value(char* buf, size_t n, double v) {
    return std::isfinite(v) ? std::snprintf(buf, n, ",%.9g", v) : std::snprintf(buf, n, ",");
}

}  // namespace

void write_face_csv(std::ostream& out, const ExportInput& in) {
    out << "face,stage,qc,log_area,angle_err_deg_0,angle_err_deg_1,angle_err_deg_2,flipped,degenerate\n";
    char buf[256];
    for (size_t k = 0; k < in.maps.size(); ++k) {
        const FaceDistortion d = map_distortion(in, k);
        const std::string& stage = in.maps[k].name;
        for (Eigen::Index f = 0; f < d.qc.size(); ++f) {
            int n = std::snprintf(buf, sizeof buf, "%ld,%s", long(f), stage.c_str());
            n += put_value(buf + n, sizeof buf - n, d.qc[f]);
            // A degenerate face has no area ratio (the summaries leave it out too); 0 read as "exact".
            n += put_value(buf + n, sizeof buf - n, d.degenerate[f] ? NAN : d.log_area[f]);
            for (int c = 0; c < 3; ++c) n += put_value(buf + n, sizeof buf - n, d.angle_err_deg(f, c));
            n += std::snprintf(buf + n, sizeof buf - n, ",%d,%d\n", int(d.flipped[f]), int(d.degenerate[f]));
            out.write(buf, n);
        }
    }
}

void export_face_csv(const ExportInput& in, const std::string& path) {
    write_file_atomic(path, [&](std::ostream& out) { write_face_csv(out, in); });
}

}  // namespace bfree
