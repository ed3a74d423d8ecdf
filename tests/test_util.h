#pragma once
#include <string>

#include "core/mesh/mesh.h"
#include "core/ops/stiffness.h"

namespace bfree::test {
std::string data_path(const std::string& name);  // tests/data/<name>
std::string asset_path(const std::string& name); // assets/<name>
std::string temp_dir();                          // this test's directory, emptied on first use
struct CliResult {
    int code;
    std::string out, err;
};
CliResult run_cli(const std::string& args);      // runs the bfree binary

// Writes V and F as a plain OBJ (no texture coordinates); returns the path.
std::string write_obj(const std::string& path, const Mesh& mesh);
std::string write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);
// A 2x2 grid with two fins on its boundary edge (0,1): three faces on one edge.
Mesh finned_grid();
// tests/bench/holed_plane.py's unit plane of n by n quads, z = wave sin(3x) cos(2y), with the quad
// removed at every step-th one in both directions away from the rim: a disk with many holes.
Mesh holed_plane(int n, int step, double wave = 0.3);

// tests/data/camel.off cut open by auto_cut (9.8K vertices, 626 on the boundary), made once.
const Mesh& camel_disk();
// m's cot Laplacian with vertex 0 pinned (its row and column dropped): SPD, #V-1 square.
SparseMatrix pinned_laplacian(const Mesh& m);
}  // namespace bfree::test
