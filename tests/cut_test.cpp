#include <gtest/gtest.h>

#include <set>

#include "core/cut/auto_cut.h"
#include "core/cut/cut_io.h"
#include "core/cut/cut_mesh.h"
#include "core/cut/dijkstra.h"
#include "core/error.h"
#include "core/mesh/shapes.h"
#include "core/cut/cut_check.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/validate.h"
#include "core/pipeline/pipeline.h"

#include <cmath>

using namespace bfree;

TEST(Cut, CylinderAlongAGeneratrixBecomesADisk) {
    const int rings = 5, sectors = 16;
    const Mesh c = open_cylinder(rings, sectors, 2.0);
    EdgeList seam(rings, 2);
    for (int r = 0; r < rings; ++r) seam.row(r) << r * sectors, (r + 1) * sectors;
    const CutMesh cut = cut_along_edges(c, seam);
    const MeshReport r = inspect(cut.mesh);
    EXPECT_EQ(r.boundary_loops.size(), 1u);
    EXPECT_EQ(r.euler_characteristic, 1);
    EXPECT_TRUE(r.is_disk());
    EXPECT_EQ(cut.mesh.num_vertices(), c.num_vertices() + rings + 1);
    EXPECT_EQ(cut.mesh.num_faces(), c.num_faces());
    EXPECT_NEAR(surface_area(cut.mesh), surface_area(c), 1e-12);
    for (int i = 0; i < cut.mesh.num_vertices(); ++i)
        EXPECT_EQ(cut.mesh.V.row(i), c.V.row(cut.to_original[i]));
}

TEST(Cut, EmptyCutIsTheIdentityAndDropsUnreferencedVertices) {
    Mesh d = disk(2, 6);
    const CutMesh same = cut_along_edges(d, EdgeList(0, 2));
    EXPECT_EQ(same.mesh.F, d.F);
    d.V.conservativeResize(d.V.rows() + 1, 3);
    d.V.row(d.V.rows() - 1).setConstant(7.0);
    EXPECT_EQ(cut_along_edges(d, EdgeList(0, 2)).mesh.num_vertices(), d.num_vertices() - 1);
}

// The loader's shortcut for meshes with nothing to cut must give exactly what the cut gives.
TEST(Cut, IdentityCutEqualsTheEmptyCutOnACleanMesh) {
    const Mesh lion = read_mesh(std::string(BFREE_SOURCE_DIR) + "/tests/data/lion.off").mesh;
    const MeshReport r = inspect(lion);
    ASSERT_TRUE(r.is_manifold());
    ASSERT_EQ(r.unreferenced_vertices, 0);
    const CutMesh cut = cut_along_edges(lion, EdgeList(0, 2)), same = identity_cut(lion);
    EXPECT_EQ(same.mesh.F, cut.mesh.F);
    EXPECT_EQ(same.mesh.V, cut.mesh.V);
    EXPECT_EQ(same.to_original, cut.to_original);
}

TEST(Cut, NonEdgeIsRefused) {
    EdgeList e(1, 2);
    e << 0, 12;
    EXPECT_THROW(cut_along_edges(disk(2, 6), e), InvalidInputError);
}

TEST(Dijkstra, ShortestPathOnAGridIsStraightAndDeterministic) {
    const Mesh g = grid(10, 10);
    const EdgeGraph graph(g);
    const std::vector<int> p = graph.shortest_path(0, 10);  // along the bottom row
    ASSERT_EQ(p.size(), 11u);
    for (int k = 0; k <= 10; ++k) EXPECT_EQ(p[k], k);
    EXPECT_THROW(graph.shortest_path(0, 9999), InvalidInputError);
    // Through 10: along the bottom row, then straight up the right column (10 + 11 k).
    std::vector<int> expected(p);
    for (int k = 1; k <= 10; ++k) expected.push_back(10 + 11 * k);
    EXPECT_EQ(path_through(graph, {0, 10, 120}), expected);
    // Two shortest paths of the same length to vertex 11 (2, 1) of a unit grid, 9 vertices a row:
    // 0-1-11 and 0-10-11. The tie goes to the smaller vertex (dijkstra.h).
    EXPECT_EQ(EdgeGraph(grid(8, 8, 8, 8)).shortest_path(0, 11), (std::vector<int>{0, 1, 11}));
}

TEST(Dijkstra, PolylineEdgesAreConsecutivePairsOnce) {
    // Two polylines sharing the edge 2-3 (once each way): each edge once, smaller index first.
    const EdgeList e = polyline_edges({{5, 2, 3}, {3, 2, 7}, {9}});
    ASSERT_EQ(e.rows(), 3);
    std::set<std::pair<int, int>> got;
    for (int k = 0; k < e.rows(); ++k) {
        EXPECT_LT(e(k, 0), e(k, 1));
        got.insert({e(k, 0), e(k, 1)});
    }
    EXPECT_EQ(got, (std::set<std::pair<int, int>>{{2, 5}, {2, 3}, {2, 7}}));
}

TEST(AutoCut, ClosedGenusZeroBecomesADiskWithTheSameArea) {
    const Mesh s = icosphere(3);
    for (int k : {2, 3, 6}) {
        const AutoCut cut = landmark_tree_cut(s, k);
        EXPECT_EQ(int(cut.landmarks.size()), k);
        const CutMesh opened = cut_along_edges(s, cut.edges);
        EXPECT_TRUE(inspect(opened.mesh).is_disk()) << k;
        EXPECT_NEAR(surface_area(opened.mesh), surface_area(s), 1e-12);
    }
}

TEST(CutIo, EdgeListsAndSelectionsParse) {
    const CutFile e = parse_cut_file("a.cut", "# header\n0 1  # trailing comment\n\n1 2\n", 5);
    EXPECT_EQ(e.edges.rows(), 2);
    const CutFile s = parse_cut_file("a.selection.txt", "3 4\n\n0 1 1 2\n", 5);
    EXPECT_EQ(s.edges.rows(), 2);
    EXPECT_TRUE(s.landmarks.empty());
    const CutFile l = parse_cut_file("b.selection.txt", "3 4 0\n\n\n", 5);
    EXPECT_EQ(l.landmarks, (std::vector<int>{3, 4, 0}));
    EXPECT_THROW(parse_cut_file("c.cut", "0 1 2\n", 5), IoError);
    EXPECT_THROW(parse_cut_file("c.cut", "0 7\n", 5), IoError);
    EXPECT_THROW(parse_cut_file("c.cut", "3 3\n", 5), IoError);
    EXPECT_EQ(parse_cut_file("d.cut", format_edge_list(e.edges, "two\nlines"), 5).edges, e.edges);
    // A byte order mark before the first line is skipped, in every cut format (it had read as
    // "expected an integer, got binary data").
    const std::string bom = "\xEF\xBB\xBF";
    EXPECT_EQ(parse_cut_file("b.cut", bom + "0 1\n1 2\n", 5).edges, e.edges);
    EXPECT_EQ(parse_cut_file("b.selection.txt", bom + "3 4\n\n0 1 1 2\n", 5).edges.rows(), 2);
    EXPECT_EQ(parse_cut_file("b.paths", bom + "path 0 1 2\n", 5).picks.size(), 1u);
    // An edge repeated, either way round, is one edge (its repeats had become paths of their own);
    // a pair that is no edge is named by its place in the file, repeats counted.
    const CutFile twice = parse_cut_file("t.cut", "0 1\n1 2\n0 1\n2 1\n", 5);
    EdgeList mesh_edges(3, 2);
    mesh_edges << 0, 1, 1, 2, 2, 3;
    const EdgeList once = checked_cut_edges("t.cut", twice.edges, mesh_edges);
    ASSERT_EQ(once.rows(), 2);
    EXPECT_EQ(once.row(1), Eigen::RowVector2i(1, 2));
    const CutFile wrong = parse_cut_file("w.cut", "0 1\n0 1\n1 3\n", 5);
    try {
        checked_cut_edges("w.cut", wrong.edges, mesh_edges);
        ADD_FAILURE();
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "w.cut: pair 3 (1, 3) is not an edge of the mesh");
    }
}

namespace {
std::string data(const std::string& name) { return std::string(BFREE_SOURCE_DIR) + "/tests/data/" + name; }

// Surjective map back, same faces, same area, manifold disk.
void expect_valid_disk_cut(const Mesh& mesh, const EdgeList& edges) {
    const CutMesh cut = cut_along_edges(mesh, edges);
    const MeshReport r = inspect(cut.mesh);
    EXPECT_TRUE(r.is_disk()) << r.topology();
    EXPECT_TRUE(r.is_manifold());
    EXPECT_NEAR(surface_area(cut.mesh), surface_area(mesh), 1e-9 * surface_area(mesh));
    std::vector<char> hit(mesh.num_vertices(), 0);
    for (int v : cut.to_original) hit[v] = 1;
    for (int f = 0; f < mesh.num_faces(); ++f)
        for (int c = 0; c < 3; ++c) EXPECT_TRUE(hit[mesh.F(f, c)]);
}
}  // namespace

// A tetrahedron's two farthest vertices share an edge: a cut of one edge opens nothing, and
// the error says so plainly (it had read "it left cut does not open the mesh yet").
TEST(AutoCut, OneEdgeCutIsRefusedPlainly) {
    Mesh tet;
    tet.V.resize(4, 3);
    tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    tet.F.resize(4, 3);
    tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
    AutoCutOptions two;
    two.landmarks = 2;
    try {
        auto_cut(tet, two);
        FAIL() << "a one-edge cut was accepted";
    } catch (const TopologyError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "automatic cut (tree of shortest paths joining 2 landmarks) did not make a disk: cut does not open "
                  "the mesh yet: a path needs two or more edges; try more landmarks");
    }
    EXPECT_TRUE(inspect(cut_along_edges(tet, auto_cut(tet, {}).edges).mesh).is_disk());
}

// The cut graph's lengths do not underflow: at 1e-170 every edge had been 0 long, and the cut
// ran out of memory. It opens the mesh into a disk as at unit size (near ties of lengths may
// go another way at roundoff level).
TEST(AutoCut, TinyMeshesAreCutAsAtUnitSize) {
    const Mesh s = icosphere(3);
    Mesh tiny = s;
    tiny.V *= 1e-170;
    const AutoCut cut = auto_cut(tiny, {}), unit = auto_cut(s, {});
    EXPECT_TRUE(inspect(cut_along_edges(tiny, cut.edges).mesh).is_disk());
    EXPECT_EQ(cut.landmarks.size(), unit.landmarks.size());
    EXPECT_NEAR(double(cut.edges.rows()), double(unit.edges.rows()), 0.1 * double(unit.edges.rows()));
}

TEST(AutoCut, TorusAndGenusThreeMeshesBecomeDisks) {
    expect_valid_disk_cut(torus(24, 12), auto_cut(torus(24, 12)).edges);
    for (const char* name : {"3torus.off", "elephant.off"}) {
        const Mesh m = read_mesh(data(name)).mesh;
        ASSERT_EQ(inspect(m).genus, 3) << name;
        const AutoCut cut = auto_cut(m);
        EXPECT_NE(cut.method.find("3 handles"), std::string::npos);
        expect_valid_disk_cut(m, cut.edges);
    }
}

// A genus-2 femur: its two handles are cut near one end, and the loops alone leave the long
// shaft uncut, which stage 0 squeezes (fixed-qh area_log_abs_mean 4.1). The branches out to the
// far extremities open it (0.55). Asked for, the count is what the user gave.
TEST(AutoCut, BranchesOpenTheProtrusionsTheHandleLoopsMiss) {
    const Mesh femur = read_mesh(data("femur.off")).mesh;
    ASSERT_EQ(inspect(femur).genus, 2);
    const AutoCut cut = auto_cut(femur);
    expect_valid_disk_cut(femur, cut.edges);
    EXPECT_NE(cut.method.find("branch"), std::string::npos) << cut.method;
    auto area = [&](const EdgeList& edges) {
        Pipeline p(cut_along_edges(femur, edges).mesh);
        EXPECT_TRUE(p.run_all());
        return p.record(Stage::FixedQH).result.metrics.area_log_abs_mean;
    };
    const double loops_only = area(handle_cut(femur)), with_branches = area(cut.edges);
    EXPECT_GT(loops_only, 2.0);
    EXPECT_LT(with_branches, 0.25 * loops_only);
    const AutoCut three = auto_cut(femur, {3, false});
    EXPECT_NE(three.method.find("3 branches"), std::string::npos) << three.method;
    expect_valid_disk_cut(femur, three.edges);
    // A mesh without protrusions far from its loops gets none.
    EXPECT_EQ(auto_cut(torus(24, 12)).method.find("branch"), std::string::npos);
}

TEST(AutoCut, AnnulusIsJoinedAndHolesAreKeptUnlessAsked) {
    const Mesh tube = open_cylinder(6, 20, 1.0);
    const AutoCut cut = auto_cut(tube);
    expect_valid_disk_cut(tube, cut.edges);
    EXPECT_EQ(inspect(cut_along_edges(tube, cut.edges).mesh).boundary_loops.size(), 1u);
    const Mesh lion = read_mesh(data("lion.off")).mesh;  // disk with 4 holes
    EXPECT_EQ(auto_cut(lion).edges.rows(), 0);
    const AutoCut joined = auto_cut(lion, {0, true});
    EXPECT_EQ(inspect(cut_along_edges(lion, joined.edges).mesh).boundary_loops.size(), 1u);
}

TEST(AutoCut, DefaultLandmarksFindTheBunnyExtremities) {
    const Mesh bunny = read_mesh(std::string(BFREE_SOURCE_DIR) + "/assets/bunny.off").mesh;
    EXPECT_EQ(default_landmark_count(bunny), 5);
    expect_valid_disk_cut(bunny, auto_cut(bunny).edges);
}

TEST(Cut, CgalLionSeamOpensADartFromTheOuterBoundary) {
    // CGAL's seam example: 66 edges from the outer loop into the face; topology unchanged
    // (disk with 4 holes), the outer loop grows by both sides of the seam.
    const Mesh lion = read_mesh(data("lion.off")).mesh;
    const CutFile seam = read_cut_file(data("lion.selection.txt"), lion.num_vertices());
    ASSERT_EQ(seam.edges.rows(), 66);
    const CutMesh cut = cut_along_edges(lion, seam.edges);
    const MeshReport r = inspect(cut.mesh);
    EXPECT_EQ(r.topology(), "disk with 4 holes");
    EXPECT_EQ(cut.mesh.num_vertices(), lion.num_vertices() + 66);
    EXPECT_EQ(r.boundary_loops[0].vertices, 36 + 2 * 66);
}

TEST(Dijkstra, PathLengthsOnAUnitGridAreGraphDistances) {
    const Mesh g = grid(8, 8, 8.0, 8.0);  // unit squares split along the (1,1) diagonal
    const EdgeGraph graph(g);
    const std::vector<double> d = graph.distances({0});
    for (int j = 0; j <= 8; ++j)
        for (int i = 0; i <= 8; ++i) {
            const int v = j * 9 + i;
            const double expect = std::min(i, j) * std::sqrt(2.0) + std::abs(i - j);
            EXPECT_NEAR(d[v], expect, 1e-12);
            const std::vector<int> p = graph.shortest_path(0, v);
            double length = 0;
            for (size_t k = 0; k + 1 < p.size(); ++k) length += (g.V.row(p[k]) - g.V.row(p[k + 1])).norm();
            EXPECT_NEAR(length, expect, 1e-12);
        }
}

TEST(CutCheck, ExplainsWhatACutLeaves) {
    EXPECT_NE(check_cut(icosphere(2), EdgeList(0, 2)).message.find("draw a cut"), std::string::npos);
    const Mesh t = torus(16, 8);
    EdgeList ring(8, 2);  // one meridian: still genus... no, a meridian opens the tube: annulus
    for (int j = 0; j < 8; ++j) ring.row(j) << j, (j + 1) % 8;
    const CutCheck meridian = check_cut(t, ring);
    EXPECT_TRUE(meridian.is_disk);
    EXPECT_NE(meridian.message.find("collapses"), std::string::npos);
    const Mesh tube = open_cylinder(4, 12, 1.0);
    EdgeList two(8, 2);
    for (int r = 0; r < 4; ++r) {
        two.row(r) << r * 12, (r + 1) * 12;
        two.row(4 + r) << r * 12 + 6, (r + 1) * 12 + 6;
    }
    EXPECT_NE(check_cut(tube, two).message.find("2 pieces"), std::string::npos);
    const Mesh d = disk(6, 16);
    EdgeList slit(2, 2);
    slit << 17, 33, 33, 49;  // radial, inside the disk
    EXPECT_NE(check_cut(d, slit).message.find("interior slit"), std::string::npos);
    // A handle left: a torus with one face taken out has a boundary but is genus 1 still.
    Mesh holed = torus(16, 8);
    holed.F.conservativeResize(holed.F.rows() - 1, 3);
    const CutCheck partial = check_cut(holed, EdgeList(0, 2));
    EXPECT_FALSE(partial.is_disk);
    EXPECT_NE(partial.message.find("still genus 1: add a cut through the handle"), std::string::npos) << partial.message;
}

TEST(Cut, PruneRemovesDanglingBranchesOnly) {
    const Mesh s = icosphere(2);
    const AutoCut tree = landmark_tree_cut(s, 4);
    EXPECT_EQ(prune_dangling(s, tree.edges).rows(), 0);  // a tree on a closed surface is all branches
    const Mesh t = torus(16, 8);
    const EdgeList loops = handle_cut(t);
    EXPECT_EQ(prune_dangling(t, loops).rows(), loops.rows());
}

// Cut names are recognised in any case, as mesh extensions are.
TEST(CutIo, FileNamesInAnyCase) {
    EXPECT_TRUE(is_cut_file_name("a.CUT"));
    EXPECT_TRUE(is_cut_file_name("a.Edges"));
    EXPECT_EQ(cut_format("A.SELECTION.TXT"), CutFormat::Selection);
    EXPECT_EQ(cut_format("a.PATHS"), CutFormat::Paths);
    EXPECT_FALSE(is_cut_file_name("a.obj"));
    EXPECT_FALSE(is_cut_file_name("cut"));
}

TEST(CutIo, PathsAndSelectionRoundTrip) {
    const std::vector<std::vector<int>> picks{{3, 9, 4}, {1, 2}};
    EXPECT_EQ(parse_cut_file("x.paths", format_paths(picks, "picked"), 10).picks, picks);
    EdgeList e(2, 2);
    e << 0, 1, 1, 2;
    EXPECT_EQ(parse_cut_file("x.selection.txt", format_selection(e), 10).edges, e);
    EXPECT_THROW(parse_cut_file("x.paths", "path 1\n", 10), IoError);
    EXPECT_THROW(parse_cut_file("x.paths", "line 1 2\n", 10), IoError);
}
