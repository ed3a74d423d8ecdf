#include <iostream>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/input.h"
#include "app/cli/outputs.h"
#include "app/cli/table.h"
#include "app/io/atomic_file.h"
#include "app/io/mesh_loader.h"
#include "core/cut/auto_cut.h"
#include "core/cut/cut_check.h"
#include "core/cut/dijkstra.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree::cli {
namespace {

// "1,2,3/4,5" -> {{1,2,3},{4,5}}
std::vector<std::vector<int>> parse_through(const std::string& text) {
    std::vector<std::vector<int>> lines;
    std::stringstream all(text);
    std::string line;
    while (std::getline(all, line, '/')) {
        std::vector<int> picks;
        std::stringstream items(line);
        std::string item;
        while (std::getline(items, item, ',')) {
            try {
                size_t used = 0;
                picks.push_back(std::stoi(item, &used));
                if (used != item.size()) throw std::invalid_argument(item);
            } catch (const std::exception&) {
                throw UsageError("--through: '" + item + "' is not a vertex index");
            }
        }
        if (picks.size() < 2) throw UsageError("--through: each polyline needs at least two vertices");
        lines.push_back(picks);
    }
    if (lines.empty()) throw UsageError("--through needs vertex indices");
    return lines;
}

void check_cut_args(const Args& args) {
    if (args.positional.size() != 1) throw UsageError("cut takes one MESH");
    if (args.has("--through") == args.has("--auto")) throw UsageError("cut needs --through i,j,k[/l,m,...] or --auto");
    if (args.has("--through") && (args.has("--landmarks") || args.has("--cut-holes")))
        throw UsageError("--landmarks and --cut-holes go with --auto");
    if (!args.has("-o")) throw UsageError("cut needs -o CUTFILE");
    if (is_loadable_mesh(args.get("-o")))
        throw IoError(args.get("-o") + ": -o names a mesh file; a cut is written as an edge list, *.selection.txt or *.paths");
    require_not_input({{args.get("-o"), "-o"}}, args.positional);
}

// The cut asked for: its paths, the picks they join (as a .paths file keeps them), and how it
// was made (for the file's comment).
struct CutPaths {
    std::vector<std::vector<int>> paths, picks;
    std::string how;
};

CutPaths compute_cut(const Args& args, const Input& in) {
    CutPaths c;
    try {
        if (args.has("--auto")) {
            const int landmarks = args.integer("--landmarks", 0, 2);
            require_landmarks_fit(landmarks, in.file.mesh, in.path);
            const AutoCut cut = auto_cut(in.file.mesh, {landmarks, args.has("--cut-holes")});
            c.paths = c.picks = cut.paths;
            c.how = cut.method;
            if (!cut.landmarks.empty()) c.how += ": landmarks";
            for (int v : cut.landmarks) c.how += " " + std::to_string(v);
        } else {
            const EdgeGraph graph(in.file.mesh);
            c.picks = parse_through(args.get("--through"));
            for (const auto& line : c.picks) c.paths.push_back(path_through(graph, line));
            c.how = "through " + args.get("--through");
        }
    } catch (const InvalidInputError& e) {
        throw InvalidInputError(in.path + ": " + e.what());
    } catch (const TopologyError& e) {
        throw TopologyError(in.path + ": " + e.what());
    }
    return c;
}

// Refuses a cut that leaves no disk or has no edges (nothing is written then), with advice;
// warns where param would refuse what is written (an annulus) or it leaves a slit.
void require_usable_cut(const Args& args, const Input& in, const CutPaths& c, const EdgeList& edges, const CutCheck& check) {
    if (!check.is_disk) {
        // Pruned away: on a closed genus-0 mesh a cut is a tree, every branch ends inside, and
        // --prune removes them all; the advice is then to drop it, not to add --auto.
        const bool pruned_all = args.has("--prune") && edges.rows() == 0 && !c.paths.empty();
        throw TopologyError(in.path + ": the cut leaves no disk: " + check.message + "; nothing written (" +
                            (pruned_all ? "--prune removed every branch: a closed mesh's cut ends inside the "
                                          "surface everywhere; drop --prune"
                                        : args.has("--auto") ? "try --auto with other --landmarks" : "try --auto") +
                            ")");
    }
    // A disk needs no cut: an edge list without edges is one that param refuses ("cut file names
    // no edges"), so none is written.
    if (edges.rows() == 0)
        throw InvalidInputError(in.path + (check.message == "disk" ? ": a disk already: it needs no cut (param maps it without --cut)"
                                   : ": the cut has no edges (" + check.message + ")" +
                                         (check.after.boundary_loops.size() > 2 && !args.has("--cut-holes")
                                              ? "; --cut-holes joins the holes to the outer loop"
                                              : "")) +
                                "; nothing written");
    // An annulus or an interior slit is written, but param refuses the annulus unless its hole
    // is filled: a warning on stderr, as param's are, not a note.
    if (check.message != check.after.topology())
        std::cerr << "bfree: warning: " << in.path << ": " << check.message
                  << (check.after.boundary_loops.size() == 2 ? "; param takes it only with --holes fill" : "") << "\n";
}

}  // namespace

int cmd_cut(int argc, char** argv) {
    const Args args = parse_args(argc, argv, 2, {"--through", "-o", "--landmarks"}, {"--auto", "--cut-holes", "--prune"});
    check_cut_args(args);
    const Input in = load_input(args.positional[0]);
    require_clean(in.report, in.path, in.file.origin);
    const CutPaths c = compute_cut(args, in);
    // --prune drops branches that end inside the surface (slits that open nothing needed).
    const EdgeList edges = args.has("--prune") ? prune_dangling(in.file.mesh, polyline_edges(c.paths)) : polyline_edges(c.paths);
    const CutCheck check = check_cut(in.file.mesh, edges);
    std::cout << "before: " << in.report.topology() << "\nafter:  " << check.after.topology() << " ("
              << edges.rows() << " cut edges)\n";
    require_usable_cut(args, in, c, edges, check);
    const std::string comment = "bfree cut of " + in.path + ", " + c.how;
    require_stdout();
    write_file_atomic(args.get("-o"), [&](std::ostream& out) {
        switch (cut_format(args.get("-o"))) {
            case CutFormat::Selection: out << format_selection(edges); break;
            case CutFormat::Paths: out << format_paths(c.picks, comment); break;
            case CutFormat::EdgeList: out << format_edge_list(edges, comment); break;
        }
    });
    return kExitOk;
}

}  // namespace bfree::cli
