#include "app/cli/input.h"

#include "core/cut/dijkstra.h"
#include "core/error.h"

namespace bfree::cli {

EdgeList cut_edges_of(const Input& in) {
    if (!in.cut) return EdgeList(0, 2);
    if (in.cut->edges.rows() > 0 || in.cut->landmarks.size() < 2) return in.cut->edges;
    // A selection with landmarks only: join them in order by shortest paths (the paper's cut).
    const EdgeGraph graph(in.file.mesh);
    return polyline_edges({path_through(graph, in.cut->landmarks)});
}

Input load_input(const std::string& path, const std::string& cut_path) {
    Input in;
    in.path = path;
    in.file = read_mesh(path);
    in.report = inspect(in.file.mesh);
    if (!cut_path.empty()) {
        in.cut = read_cut_file(cut_path, in.file.mesh.num_vertices());
        if (in.cut->edges.rows() == 0 && in.cut->landmarks.size() < 2)
            throw IoError(cut_path + ": cut file names no edges");
        check_cut_edges(cut_path, in.cut->edges, edge_incidence(in.file.mesh.F).E);
    }
    in.disk = cut_along_edges(in.file.mesh, cut_edges_of(in));
    in.disk_report = inspect(in.disk.mesh);
    return in;
}

}  // namespace bfree::cli
