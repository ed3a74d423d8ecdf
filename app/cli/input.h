#pragma once
// Loading what every subcommand starts from: a mesh file, checked, optionally cut.
#include <optional>
#include <string>

#include "core/cut/cut_io.h"
#include "core/cut/cut_mesh.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/validate.h"

namespace bfree::cli {

struct Input {
    std::string path;
    MeshFile file;         // the mesh as read
    MeshReport report;     // inspect() of the mesh as read
    std::optional<CutFile> cut;
    CutMesh disk;          // the mesh cut along the cut (or just compacted)
    MeshReport disk_report;
};

// Reads `path` and, when cut_path is not empty, the cut. Throws IoError / InvalidInputError
// naming the file for bad files and defects that no cut can mend.
Input load_input(const std::string& path, const std::string& cut_path);

// The cut file's edges, landmarks turned into shortest paths where the file has no edges.
EdgeList cut_edges_of(const Input& input);

}  // namespace bfree::cli
