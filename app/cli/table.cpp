#include "app/cli/table.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace bfree::cli {
namespace {
std::string num(double v, const char* fmt = "%.4f") {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}
}  // namespace

std::string format_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    std::vector<size_t> width(header.size());
    for (size_t c = 0; c < header.size(); ++c) {
        width[c] = header[c].size();
        for (const auto& r : rows) width[c] = std::max(width[c], r[c].size());
    }
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& cells) {
        for (size_t c = 0; c < cells.size(); ++c) {
            const size_t pad = width[c] - cells[c].size();
            if (c == 0) out << cells[c] << std::string(pad, ' ');
            else out << "  " << std::string(pad, ' ') << cells[c];
        }
        out << "\n";
    };
    line(header);
    for (const auto& r : rows) line(r);
    return out.str();
}

std::string stage_table(const Pipeline& p) {
    std::vector<std::vector<std::string>> rows;
    for (int k = 0; k < kNumStages; ++k) {
        const Stage s = Stage(k);
        const StageRecord& rec = p.record(s);
        if (rec.state != StageState::Done) {
            rows.push_back({stage_name(s), state_name(rec.state), "-", "-", "-", "-", "-", "-"});
            continue;
        }
        const DistortionSummary& m = rec.result.metrics;
        rows.push_back({stage_name(s), num(rec.result.seconds, "%.3f"), std::to_string(m.flipped),
                        std::to_string(m.degenerate), num(m.qc_mean),
                        num(m.area_log_abs_mean), num(m.angle_err_mean_deg, "%.3f"),
                        std::to_string(m.boundary_self_intersections)});
    }
    return format_table({"stage", "seconds", "flipped", "degenerate", "qc_mean", "area_log_abs_mean", "angle_err_mean_deg",
                         "boundary_self_intersections"},
                        rows);
}

std::string info_text(const std::string& name, const MeshReport& r) {
    std::ostringstream out;
    out << name << "\n"
        << "  vertices " << r.vertices << ", faces " << r.faces << ", edges " << r.edges << "\n"
        << "  topology: " << r.topology() << " (components " << r.components << ", Euler characteristic "
        << r.euler_characteristic << ", genus " << (r.is_manifold() ? std::to_string(r.genus) : "undefined: not a manifold")
        << ")\n"
        << "  boundary loops: " << r.boundary_loops.size() << "\n";
    // The longest first; a plane with 1,600 holes had printed 1,601 lines (--json lists them all).
    constexpr size_t kListed = 10;
    for (size_t k = 0; k < std::min(r.boundary_loops.size(), kListed); ++k)
        out << "    loop " << k << ": " << r.boundary_loops[k].vertices << " vertices, 3D length "
            << num(r.boundary_loops[k].length, "%.6g") << "\n";
    if (r.boundary_loops.size() > kListed)
        out << "    ... " << r.boundary_loops.size() - kListed << " more, none longer than "
            << num(r.boundary_loops[kListed].length, "%.6g") << " (info --json lists them all)\n";
    const std::pair<const char*, int> defects[] = {
        {"non-manifold edges", r.non_manifold_edges},     {"inconsistently wound edges", r.inconsistent_edges},
        {"non-manifold vertices", r.non_manifold_vertices}, {"zero-area faces", r.zero_area_faces},
        {"duplicate faces", r.duplicate_faces},           {"unreferenced vertices", r.unreferenced_vertices},
        {"non-finite vertices", r.non_finite_vertices},   {"vertices beyond 1e150", r.huge_vertices},
        {"faces OpenMesh rejects", r.openmesh_rejected_faces}};
    for (const auto& [label, count] : defects) out << "  " << label << ": " << count << "\n";
    return out.str();
}

}  // namespace bfree::cli
