#pragma once
// Cut files: edge lists (`i j` per line, 0-based vertex indices, `#` comments), CGAL
// `.selection.txt` (line 1 vertices, line 2 faces, line 3 edge vertex pairs) and bfree's
// `.paths` (one `path v0 v1 ...` line per polyline of picked vertices, joined by shortest paths,
// so an editor can reload the picks and keep editing).
#include <string>
#include <vector>

#include "core/cut/dijkstra.h"
#include "core/mesh/topology.h"

namespace bfree {

struct CutFile {
    EdgeList edges;              // #E by 2 vertex pairs as written
    std::vector<int> landmarks;  // selection line 1 (vertices), when its line 3 is empty
    std::vector<std::vector<int>> picks;  // .paths: picked vertices per polyline
};

// Reads `path` (format by name: *.selection.txt is CGAL's, anything else an edge list) and
// checks every index against `num_vertices`. Throws IoError naming the file, the line and
// the problem.
CutFile read_cut_file(const std::string& path, int num_vertices);
CutFile parse_cut_file(const std::string& name, const std::string& content, int num_vertices);

// The polylines of a .paths file (each line's picks) or of a selection's landmarks (one line),
// joined by shortest paths on `graph`; empty for an edge list. Throws IoError naming `path`
// where picks cannot be joined (different components).
std::vector<std::vector<int>> joined_picks(const std::string& path, const CutFile& file, const EdgeGraph& graph);

// The cut's pairs, each edge once, checked against the mesh's edges (#E by 2): throws IoError
// naming the file and the first pair (as numbered in the file) that is no edge.
EdgeList checked_cut_edges(const std::string& name, const EdgeList& cut, const EdgeList& mesh_edges);

// Writes an edge list with a comment header.
std::string format_edge_list(const EdgeList& edges, const std::string& comment);

// CGAL selection text: empty vertex and face lines, the edges on line 3.
std::string format_selection(const EdgeList& edges);

// bfree .paths text with a comment header.
std::string format_paths(const std::vector<std::vector<int>>& picks, const std::string& comment);

// The format a cut file name implies.
enum class CutFormat { EdgeList, Selection, Paths };
CutFormat cut_format(const std::string& path);

// Whether `path` is named like a cut file (kCutExtensions; case-insensitive).
bool is_cut_file_name(const std::string& path);
constexpr const char* kCutExtensions = ".cut .edges .txt .paths .selection.txt";

}  // namespace bfree
