#include "core/mesh/validate.h"

#include <cstdio>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <future>

#include "core/error.h"
#include "core/mesh/openmesh_adapter.h"
#include "core/mesh/topology.h"
#include "core/mesh/weld.h"
#include "core/parallel.h"

namespace bfree {
namespace {

bool is_zero_area(const Mesh& mesh, int f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (a == b || b == c || a == c) return true;
    const double l = longest_edge(mesh, f);
    if (!(l > 0.0)) return true;
    // Edges divided by the longest first: their cross product at 1e-100 had underflowed to 0.
    const Eigen::RowVector3d p = mesh.V.row(a), e1 = (mesh.V.row(b) - p) / l, e2 = (mesh.V.row(c) - p) / l;
    return e1.cross(e2).norm() <= 1e-12;
}

void count_face_defects(const Mesh& mesh, MeshReport& r) {
    // Duplicates share their smallest vertex: bucket faces by it (counting sort), then sort each
    // small bucket by the other two (one global sort took 0.2 s at 1.25M faces).
    const int nf = mesh.num_faces(), nv = mesh.num_vertices();
    std::vector<std::array<int, 3>> key(nf);
    std::vector<int> start(nv + 1, 0);
    for (int f = 0; f < nf; ++f) {
        if (is_zero_area(mesh, f)) r.zero_area_face_ids.push_back(f);
        key[f] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
        std::sort(key[f].begin(), key[f].end());
        if (key[f][0] >= 0 && key[f][2] < nv) ++start[key[f][0] + 1];
    }
    for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<std::array<int, 3>> bucket(start[nv]);  // (middle, largest, face)
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
        if (key[f][0] >= 0 && key[f][2] < nv) bucket[fill[key[f][0]]++] = {key[f][1], key[f][2], f};
    for (int v = 0; v < nv; ++v) {
        std::sort(bucket.begin() + start[v], bucket.begin() + start[v + 1]);
        for (int k = start[v] + 1; k < start[v + 1]; ++k)
            if (bucket[k][0] == bucket[k - 1][0] && bucket[k][1] == bucket[k - 1][1])
                r.duplicate_face_ids.push_back(bucket[k][2]);
    }
    std::sort(r.duplicate_face_ids.begin(), r.duplicate_face_ids.end());
    r.zero_area_faces = static_cast<int>(r.zero_area_face_ids.size());
    r.duplicate_faces = static_cast<int>(r.duplicate_face_ids.size());
}

void count_vertex_defects(const Mesh& mesh, const EdgeIncidence& inc, MeshReport& r) {
    std::vector<char> referenced(mesh.num_vertices(), 0);
    for (int k = 0; k < mesh.F.size(); ++k) referenced[mesh.F.data()[k]] = 1;
    for (int i = 0; i < mesh.num_vertices(); ++i) {
        if (!referenced[i]) ++r.unreferenced_vertices;
        if (!mesh.V.row(i).allFinite()) ++r.non_finite_vertices;
        else if (mesh.V.row(i).cwiseAbs().maxCoeff() > kMaxCoordinate) ++r.huge_vertices;
    }
    // A vertex with several fans (joined only through manifold edges) is non-manifold.
    CornerVertices fans = split_along_edges(mesh.F, mesh.num_vertices(), inc,
                                            std::vector<char>(inc.E.rows(), 0));
    for (size_t k = 1; k < fans.origin.size(); ++k)
        if (fans.origin[k] == fans.origin[k - 1] &&
            (r.non_manifold_vertex_ids.empty() || r.non_manifold_vertex_ids.back() != fans.origin[k]))
            r.non_manifold_vertex_ids.push_back(fans.origin[k]);
    r.non_manifold_vertices = static_cast<int>(r.non_manifold_vertex_ids.size());
}

}  // namespace

// Vertices whose exact position another vertex has too (+0 and -0 alike).
int count_coincident_vertices(const RowMatrix3d& V) {
    PositionWelder weld;
    std::vector<int> uses;
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
        const int at = weld.add({V(v, 0), V(v, 1), V(v, 2)});
        if (at >= int(uses.size())) uses.resize(size_t(at) + 1, 0);
        ++uses[size_t(at)];
    }
    int shared = 0;
    for (int n : uses) shared += n > 1 ? n : 0;
    return shared;
}

MeshReport inspect(const Mesh& mesh) {
    MeshReport r;
    r.vertices = mesh.num_vertices();
    r.faces = mesh.num_faces();
    if (r.faces == 0) return r;
    // Face defects (their own fields of r) on another thread while the edge passes run here.
    MeshReport faces_part;
    auto face_defects = std::async(r.faces >= kParallelMinFaces ? std::launch::async : std::launch::deferred,
                                   [&] { count_face_defects(mesh, faces_part); });
    const EdgeIncidence inc = edge_incidence(mesh.F);
    r.edges = static_cast<int>(inc.E.rows());
    for (int e = 0; e < r.edges; ++e) {
        if (inc.face_count[e] > 2) ++r.non_manifold_edges;
        else if (inc.same_winding[e] > 0) ++r.inconsistent_edges;
    }
    r.components = count_face_components(mesh.F, r.vertices);
    if (r.components > 1) r.coincident_vertices = count_coincident_vertices(mesh.V);
    for (const auto& loop : boundary_loops(mesh.F, r.vertices))
        r.boundary_loops.push_back({static_cast<int>(loop.size()), loop_length(mesh.V, loop)});
    std::sort(r.boundary_loops.begin(), r.boundary_loops.end(),
              [](const BoundaryLoopInfo& a, const BoundaryLoopInfo& b) { return a.length > b.length; });
    count_vertex_defects(mesh, inc, r);
    r.extent = bounding_diagonal(mesh);
    face_defects.get();
    r.zero_area_faces = faces_part.zero_area_faces;
    r.duplicate_faces = faces_part.duplicate_faces;
    r.zero_area_face_ids = std::move(faces_part.zero_area_face_ids);
    r.duplicate_face_ids = std::move(faces_part.duplicate_face_ids);
    r.euler_characteristic = (r.vertices - r.unreferenced_vertices) - r.edges + r.faces;
    r.genus = (2 * r.components - r.euler_characteristic - int(r.boundary_loops.size())) / 2;
    // OpenMesh's add_face fails only on non-manifold or inconsistently wound configurations,
    // so the (costly) conversion runs only when our own checks found one.
    if (!r.is_manifold()) r.openmesh_rejected_faces = static_cast<int>(to_openmesh(mesh).rejected_faces.size());
    return r;
}

std::string MeshReport::pieces_text() const {
    std::string text = "mesh has " + std::to_string(components) + " separate pieces; ";
    // Most of them (a cut's seam copies coincide too, but they are few).
    if (2 * coincident_vertices < vertices) return text + "bfree maps one connected piece at a time (split the file)";
    return text + std::to_string(coincident_vertices) + " of its " + std::to_string(vertices) +
           " vertices sit where another one does, so its faces are stored apart (a triangle soup?): weld the "
           "vertices by position (Blender: Merge by Distance)";
}

std::string MeshReport::topology() const {
    if (faces == 0) return "empty";
    if (components > 1) return std::to_string(components) + " components";
    if (!is_manifold()) return "non-manifold";
    const int loops = static_cast<int>(boundary_loops.size());
    if (loops == 0) return "closed genus " + std::to_string(genus);
    std::string s = genus == 0 ? "disk" : "genus " + std::to_string(genus) + " with boundary";
    if (loops == 2 && genus == 0) return "annulus (disk with 1 hole)";
    if (loops > 1) s += " with " + std::to_string(loops - 1) + (loops == 2 ? " hole" : " holes");
    return s;
}

namespace {

// "1 vertex has" / "3 vertices have": the count with its noun and verb agreeing.
std::string count_of(int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The same for faces, counted as in the file: a quad's two triangles are one face.
std::string faces_of(const std::vector<int>& triangles, const FileOrigin& origin, const char* one, const char* many) {
    return count_of(origin.file_faces(triangles), one, many);
}

}  // namespace

void require_clean(const MeshReport& r, const std::string& name, const FileOrigin& origin) {
    const std::string prefix = name + ": ";
    if (r.faces == 0) throw InvalidInputError(prefix + "mesh has no faces");
    if (r.non_finite_vertices > 0)
        throw InvalidInputError(prefix + count_of(r.non_finite_vertices, "vertex has", "vertices have") +
                                " NaN or infinite coordinates");
    if (r.huge_vertices > 0)
        throw InvalidInputError(prefix + count_of(r.huge_vertices, "vertex has", "vertices have") +
                                " coordinates beyond 1e150, where areas overflow; rescale the mesh");
    if (r.extent > 0.0 && r.extent < kMinExtent) {
        char size[32];
        std::snprintf(size, sizeof size, "%.3g", r.extent);
        throw InvalidInputError(prefix + "mesh is " + size + " across, under 1e-300: its coordinates have lost their precision "
                                "(subnormal from 1e-308); rescale the mesh");
    }
    if (r.duplicate_faces > 0)
        throw InvalidInputError(prefix + faces_of(r.duplicate_face_ids, origin, "duplicate face", "duplicate faces") +
                                " (first: " + origin.face(r.duplicate_face_ids.front()) + ")");
    if (r.zero_area_faces > 0)
        throw InvalidInputError(prefix + faces_of(r.zero_area_face_ids, origin, "zero-area face", "zero-area faces") +
                                " (first: " + origin.face(r.zero_area_face_ids.front()) + ")");
    if (r.non_manifold_edges > 0)
        throw InvalidInputError(prefix + count_of(r.non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                                " (more than two faces on one edge)");
    if (r.inconsistent_edges > 0)
        throw InvalidInputError(prefix + count_of(r.inconsistent_edges, "edge", "edges") +
                                " with inconsistently oriented faces (fix the winding)");
    if (r.non_manifold_vertices > 0)
        throw InvalidInputError(prefix +
                                count_of(r.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                                " (first: " + origin.vertex(r.non_manifold_vertex_ids.front()) + ")");
    if (r.faces == 1)
        throw InvalidInputError(prefix + "mesh is a single triangle: there is nothing to parameterize");
}

void require_disk(const MeshReport& r, const std::string& name, bool allow_annulus) {
    const std::string prefix = name + ": ";
    require_clean(r, name);
    if (r.components > 1)
        throw TopologyError(prefix + r.pieces_text());
    if (r.boundary_loops.empty())
        throw TopologyError(prefix + "mesh is closed (genus " + std::to_string(r.genus) +
                            "); give a cut to open it into a disk (CLI: --cut FILE or --auto-cut; viewer: the cut tool or Auto cut)");
    if (r.genus > 0)
        throw TopologyError(prefix + "mesh has genus " + std::to_string(r.genus) + " with " +
                            std::to_string(r.boundary_loops.size()) +
                            " boundary loops; cut through every handle to make a disk (CLI: --cut FILE or --auto-cut; viewer: the cut tool or Auto cut)");
    if (r.boundary_loops.size() == 2 && !allow_annulus)
        throw TopologyError(prefix + "mesh is an annulus (2 boundary loops, 3D lengths " +
                            std::to_string(r.boundary_loops[0].length) + " and " +
                            std::to_string(r.boundary_loops[1].length) +
                            "); its map collapses unless the hole is cut to the outer loop or filled "
                            "(CLI: --auto-cut, --cut FILE or --holes fill; viewer: Auto cut, the cut tool or holes: fill)");
}

}  // namespace bfree
