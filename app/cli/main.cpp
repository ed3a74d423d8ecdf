// bfree: command-line front end of the core pipeline.
#include <csignal>
#include <cstring>
#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/error.h"

namespace {

const char* kUsage = R"(usage: bfree <command> [options]

commands:
  info MESH [--json] [--cut FILE | --auto-cut [--landmarks N] [--cut-holes]]
      validation report: counts, components, boundary loops, genus, defects (and after the cut)
  param MESH [--cut FILE | --auto-cut [--landmarks N] [--cut-holes]]
             [-o OUT.obj] [--stages-dir DIR] [--report FILE.json]
             [--final circle|free-conformal|free-qh|fixed-qh|refined|repaired] [--holes natural|fill]
             [--weights cotan|mean-value] [--tensor inverse|literal] [--no-fixed-qh]
             [--spacing arc-length|uniform|sqrt-length]
             [--refine N [--refine-from free-conformal|free-qh] [--refine-tol T]]
             [--repair [--repair-from STAGE] [--no-polish] [--whole-chart settled|input]]
             [--texture-size N] [--checkers N] [--all-stages-uv] [--bake-heatmap qc|area]
             [--layout-png FILE.png] [--faces-csv FILE.csv]
      run the boundary-free pipeline and print the per-stage table;
      --refine adds N more local/global (ARAP) steps as stage 'refined', --repair removes flips
      and boundary overlaps as stage 'repaired' (from the last stage run; where that repair leaves
      faults or squeezed faces, from an earlier stage, warned; --repair-from: that stage only),
      then lets the freed region aim for its 3D shape (--no-polish: only its input shape); a
      repair of the whole chart goes on until SCAF settles (--whole-chart input: stops once it is
      as good as its input);
      -o writes the last stage;
      -o also takes OUT.glb or OUT.gltf (textured with a checker, like OUT.obj's .mtl/.png)
  metrics UVMESH.obj|UVMESH.glb|UVMESH.gltf [--json]
      METRICS.md summary of any OBJ with texture coordinates or glTF with TEXCOORD_0
  cut MESH (--through i,j,k[/l,m,...] | --auto [--landmarks N] [--cut-holes]) [--prune] -o CUTFILE
      cut along shortest paths through picked vertices, or automatically into a disk;
      --prune drops branches that end inside the surface;
      CUTFILE: edge list, *.selection.txt (CGAL) or *.paths (picked vertices)

exit codes: 0 ok, 1 usage, 2 bad input or I/O, 3 topology or solver failure
)";

}  // namespace

namespace bfree::cli {

void require_stdout() {
    if (!std::cout.flush()) throw IoError("cannot write to standard output (disk full, or the pipe closed?)");
}

}  // namespace bfree::cli

int main(int argc, char** argv) {
    using namespace bfree;
    using namespace bfree::cli;
    // A closed pipe (`bfree info --json | head -1`) is a write error, reported as any other
    // (exit 2), not a silent death by SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    if (argc < 2) {
        std::cerr << kUsage;
        return kExitUsage;
    }
    for (int i = 1; i < argc; ++i)  // `bfree --help`, and `bfree param --help` as users type it
        if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            // (> /dev/full had exited 0)
            if (!(std::cout << kUsage << std::flush)) return std::cerr << "bfree: error: cannot write to standard output\n", kExitInput;
            return kExitOk;
        }
    const std::string command = argv[1];
    try {
        const int code = command == "info"      ? cmd_info(argc, argv)
                         : command == "param"   ? cmd_param(argc, argv)
                         : command == "metrics" ? cmd_metrics(argc, argv)
                         : command == "cut"     ? cmd_cut(argc, argv)
                                                : throw UsageError("unknown command '" + command + "'");
        // A table or JSON that did not reach its file (a full disk) is a failed run:
        // `info --json > /dev/full` had exited 0.
        require_stdout();
        return code;
    } catch (const UsageError& e) {
        std::cerr << "bfree: " << e.what() << "\n" << kUsage;
        return kExitUsage;
    } catch (const TopologyError& e) {
        std::cerr << "bfree: error: " << e.what() << "\n";
        return kExitFailure;
    } catch (const SolverError& e) {
        std::cerr << "bfree: error: " << e.what() << "\n";
        return kExitFailure;
    } catch (const Error& e) {
        std::cerr << "bfree: error: " << e.what() << "\n";
        return kExitInput;
    } catch (const std::bad_alloc&) {
        std::cerr << "bfree: error: out of memory\n";
        return kExitFailure;
    } catch (const std::exception& e) {  // a library's own exception, never an abort
        std::cerr << "bfree: error: " << e.what() << "\n";
        return kExitFailure;
    }
}
