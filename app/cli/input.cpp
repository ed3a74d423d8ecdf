#include "app/cli/input.h"

#include "app/io/mesh_loader.h"
#include "core/cut/dijkstra.h"
#include "core/cut/uv_seams.h"
#include "core/error.h"

namespace bfree::cli {

namespace {

EdgeList edges_from_file(const std::string& cut_path, const Mesh& mesh) {
    const CutFile cut = read_cut_file(cut_path, mesh.num_vertices());
    if (cut.edges.rows() > 0) {
        return checked_cut_edges(cut_path, cut.edges, edge_incidence(mesh.F).E);
    }
    const std::vector<std::vector<int>> paths = joined_picks(cut_path, cut, EdgeGraph(mesh));
    if (paths.empty()) throw IoError(cut_path + ": cut file names no edges");
    return polyline_edges(paths);
}

}  // namespace

CutRequest cut_request(const Args& args) {
    CutRequest r;
    r.file = args.get("--cut");
    r.automatic = args.has("--auto-cut");
    if (!r.file.empty() && r.automatic) throw UsageError("--cut and --auto-cut exclude each other");
    if ((args.has("--landmarks") || args.has("--cut-holes")) && !r.automatic)
        throw UsageError("--landmarks and --cut-holes go with --auto-cut");
    r.auto_options.cut_holes = args.has("--cut-holes");
    r.auto_options.landmarks = args.integer("--landmarks", 0, 2);
    r.file_seams = r.file.empty() && !r.automatic;
    return r;
}

Input load_input(const std::string& path, const CutRequest& request) {
    Input in;
    in.path = path;
    in.file = load_mesh_file(path);  // glTF/GLB too
    in.report = inspect(in.file.mesh);
    if (!request.file.empty()) {
        in.has_cut = true;
        in.cut_origin = CutOrigin::File;
        in.cut_source = request.file;
        in.cut_edges = edges_from_file(request.file, in.file.mesh);
    } else if (request.automatic) {
        require_clean(in.report, path, in.file.origin);
        require_landmarks_fit(request.auto_options.landmarks, in.file.mesh, path);
        try {
            const AutoCut cut = auto_cut(in.file.mesh, request.auto_options);
            in.has_cut = true;
            in.cut_source = "auto-cut (" + cut.method + ")";
            in.cut_origin = CutOrigin::Automatic;
            in.holes_cut_asked = request.auto_options.cut_holes;
            in.cut_edges = cut.edges;
        } catch (const Error& e) {
            throw TopologyError(path + ": " + e.what());
        }
    } else if (request.file_seams && in.report.is_manifold()) {
        in.cut_edges = seam_cut(in.file.mesh, in.file.FUV);
        if (in.cut_edges.rows() > 0) {
            in.has_cut = true;
            in.cut_origin = CutOrigin::Seams;
            in.cut_source = "its " + std::to_string(in.cut_edges.rows()) + " texture seam edges";
        }
    }
    if (in.cut_edges.rows() == 0 && in.report.is_manifold() && in.report.unreferenced_vertices == 0) {
        in.disk = identity_cut(in.file.mesh);  // nothing to split: skip a second edge pass
        in.disk_report = in.report;
    } else {
        in.disk = cut_along_edges(in.file.mesh, in.cut_edges);
        in.disk_report = inspect(in.disk.mesh);
    }
    return in;
}

void require_landmarks_fit(int landmarks, const Mesh& mesh, const std::string& path) {
    if (landmarks > mesh.num_vertices())
        throw UsageError("--landmarks " + std::to_string(landmarks) + " is more than " + path + "'s " +
                         std::to_string(mesh.num_vertices()) + " vertices");
}

}  // namespace bfree::cli
