#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/input.h"
#include "app/cli/table.h"
#include "app/io/json_text.h"
#include "app/io/report.h"
#include "core/error.h"

namespace bfree::cli {
namespace {

// Why param and the viewer would refuse the mesh (empty when they take it): info describes
// any mesh, so it says so instead of failing.
std::string refusal(const Input& in) {
    try {
        require_clean(in.report, in.path, in.file.origin);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

int cmd_info(int argc, char** argv) {
    std::set<std::string> flags = kCutFlags;
    flags.insert("--json");
    const Args args = parse_args(argc, argv, 2, kCutValueOptions, flags);
    if (args.positional.size() != 1) throw UsageError("info takes one MESH");
    const Input in = load_input(args.positional[0], cut_request(args));
    if (args.has("--json")) {
        nlohmann::json j = to_json(in.report);
        j["file"] = in.path;
        j["polygons_triangulated"] = in.file.polygons_triangulated;
        j["notes"] = in.file.notes;
        if (const std::string why = refusal(in); !why.empty()) j["refused"] = why;
        if (in.has_cut) {
            j["after_cut"] = to_json(in.disk_report);
            j["after_cut"]["cut_edges"] = in.cut_edges.rows();
            j["after_cut"]["cut"] = in.cut_source;
        }
        std::cout << json_text(j, 2) << "\n";
        return kExitOk;
    }
    std::cout << info_text(in.path, in.report);
    for (const std::string& note : in.file.notes) std::cout << "  note: " << note << "\n";
    if (const std::string why = refusal(in); !why.empty()) std::cout << "  refused by param and the viewer: " << why << "\n";
    if (in.has_cut)
        std::cout << "after the cut (" << in.cut_edges.rows() << " edges):\n" << info_text(in.cut_source, in.disk_report);
    return kExitOk;
}

}  // namespace bfree::cli
