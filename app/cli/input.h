#pragma once
// Loading what every subcommand starts from: a mesh file, checked, optionally cut.
#include <optional>
#include <string>

#include "app/cli/args.h"
#include "core/cut/auto_cut.h"
#include "core/cut/cut_io.h"
#include "core/cut/cut_mesh.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/validate.h"

namespace bfree::cli {

// Where the cut comes from: a file, an automatic cut, or none.
struct CutRequest {
    std::string file;            // edge list or CGAL selection; empty = none
    bool automatic = false;      // --auto-cut
    AutoCutOptions auto_options;
    // Neither: the file's texture seams where they make the mesh a disk (core/cut/uv_seams.h),
    // so that an exported map re-read is cut as it was.
    bool file_seams = false;
};

enum class CutOrigin { None, File, Automatic, Seams };

struct Input {
    std::string path;
    MeshFile file;             // the mesh as read
    MeshReport report;         // inspect() of the mesh as read
    bool has_cut = false;
    CutOrigin cut_origin = CutOrigin::None;
    bool holes_cut_asked = false;  // --auto-cut --cut-holes
    std::string cut_source;    // the cut file, "auto-cut (method)" or "its N texture seam edges"
    EdgeList cut_edges = EdgeList(0, 2);
    CutMesh disk;              // the mesh cut along cut_edges (or just compacted)
    MeshReport disk_report;
};

// Reads `path` and the cut. Throws IoError / InvalidInputError naming the file for bad files,
// TopologyError when an automatic cut is impossible (non-manifold, several pieces).
// Landmark-only selection files are joined by shortest paths in the order given.
Input load_input(const std::string& path, const CutRequest& cut = {});

// Options naming a cut, shared by the subcommands that take one.
inline const std::set<std::string> kCutValueOptions = {"--cut", "--landmarks"};
inline const std::set<std::string> kCutFlags = {"--auto-cut", "--cut-holes"};

// --cut FILE | --auto-cut [--landmarks N] [--cut-holes]; UsageError when contradictory.
CutRequest cut_request(const Args& args);

// UsageError when --landmarks asks for more landmarks than `path`'s mesh has vertices.
void require_landmarks_fit(int landmarks, const Mesh& mesh, const std::string& path);

}  // namespace bfree::cli
