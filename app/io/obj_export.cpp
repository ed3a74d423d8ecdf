#include "app/io/obj_export.h"

#include <cstdio>
#include <sstream>

#include "app/io/atomic_file.h"

namespace bfree {

void write_uv_obj(std::ostream& out, const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                  const RowMatrix3i& FUV, const std::string& header) {
    std::istringstream lines(header);
    std::string line;
    while (std::getline(lines, line)) out << "# " << line << "\n";
    char buf[128];
    for (int i = 0; i < V.rows(); ++i) {
        std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", V(i, 0), V(i, 1), V(i, 2));
        out << buf;
    }
    for (int i = 0; i < UV.rows(); ++i) {
        std::snprintf(buf, sizeof buf, "vt %.17g %.17g\n", UV(i, 0), UV(i, 1));
        out << buf;
    }
    for (int f = 0; f < F.rows(); ++f) {
        std::snprintf(buf, sizeof buf, "f %d/%d %d/%d %d/%d\n", F(f, 0) + 1, FUV(f, 0) + 1, F(f, 1) + 1, FUV(f, 1) + 1,
                      F(f, 2) + 1, FUV(f, 2) + 1);
        out << buf;
    }
}

void save_uv_obj(const std::string& path, const RowMatrix3d& V, const RowMatrix3i& F, const RowMatrix2d& UV,
                 const RowMatrix3i& FUV, const std::string& header) {
    write_file_atomic(path, [&](std::ostream& out) { write_uv_obj(out, V, F, UV, FUV, header); });
}

}  // namespace bfree
