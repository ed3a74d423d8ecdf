#pragma once
// What a mesh is, before anything runs on it: counts, topology and defects.
#include <string>
#include <vector>

#include "core/mesh/file_origin.h"
#include "core/mesh/mesh.h"

namespace bfree {

struct BoundaryLoopInfo {
    int vertices = 0;
    double length = 0.0;  // 3D length
};

// Coordinates beyond this are refused (param, metrics): face areas, their squares, overflow.
constexpr double kMaxCoordinate = 1e150;
// Meshes smaller across are refused: their coordinates are near or in the subnormal range
// (1e-308), where they have lost their precision (at 1e-320 the written map's texture scale was inf).
constexpr double kMinExtent = 1e-300;

struct MeshReport {
    int vertices = 0;  // all rows of V
    int faces = 0;
    int edges = 0;
    int components = 0;
    std::vector<BoundaryLoopInfo> boundary_loops;  // longest first
    int euler_characteristic = 0;                  // V - E + F over referenced vertices
    int genus = 0;                                 // summed over components; valid when manifold
    int non_manifold_edges = 0;       // edges with more than two faces
    int inconsistent_edges = 0;       // edges whose two faces run the same direction
    int non_manifold_vertices = 0;    // vertices whose faces form more than one fan
    int zero_area_faces = 0;          // 2A <= 1e-12 * longest edge^2, or repeated corner
    int duplicate_faces = 0;          // faces on the same vertex set as an earlier face
    int unreferenced_vertices = 0;
    // Where there are several components: vertices at the position of another one (a triangle
    // soup, each face's corners stored apart, is all of them).
    int coincident_vertices = 0;
    int non_finite_vertices = 0;
    int huge_vertices = 0;            // |coordinate| > kMaxCoordinate: areas would overflow
    double extent = 0.0;              // bounding box diagonal
    int openmesh_rejected_faces = 0;  // faces OpenMesh's add_face refused
    std::vector<int> zero_area_face_ids, duplicate_face_ids, non_manifold_vertex_ids;

    bool is_manifold() const {
        return non_manifold_edges == 0 && inconsistent_edges == 0 && non_manifold_vertices == 0;
    }
    // Connected, manifold, genus 0, at least one boundary loop: what the pipeline accepts.
    bool is_disk() const {
        return components == 1 && is_manifold() && genus == 0 && !boundary_loops.empty();
    }
    // "disk", "disk with 2 holes", "closed genus 1", "2 components", ...
    std::string topology() const;
    // Why several pieces cannot be mapped, and what to do: split the file, or weld its vertices
    // where the pieces share positions (a soup).
    std::string pieces_text() const;
};

MeshReport inspect(const Mesh& mesh);

// Throws InvalidInputError for defects no cut can mend: no faces, non-finite coordinates,
// non-manifold or inconsistently wound edges, non-manifold vertices, duplicate or zero-area
// faces. `name` (a file name) starts the message; `origin` (MeshFile::origin) turns the first
// defect's face or vertex into its line in the file, or its face before triangulation.
void require_clean(const MeshReport& report, const std::string& name, const FileOrigin& origin = {});

// Throws TopologyError unless the surface is one disk (holes allowed): closed, genus > 0 and
// several pieces are refused, each with what to do. An annulus (exactly two loops) is refused
// unless `allow_annulus`: with free ("natural") hole vertices its map collapses (METHOD.md,
// known failure modes); filling the hole makes it a disk.
void require_disk(const MeshReport& report, const std::string& name, bool allow_annulus = false);

}  // namespace bfree
