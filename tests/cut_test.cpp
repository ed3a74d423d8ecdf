#include <gtest/gtest.h>

#include "core/cut/auto_cut.h"
#include "core/cut/cut_io.h"
#include "core/cut/cut_mesh.h"
#include "core/cut/dijkstra.h"
#include "core/error.h"
#include "core/mesh/shapes.h"
#include "core/mesh/validate.h"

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
    EXPECT_EQ(graph.shortest_path(0, 120), graph.shortest_path(0, 120));
    EXPECT_THROW(graph.shortest_path(0, 9999), InvalidInputError);
    const std::vector<int> through = path_through(graph, {0, 10, 120});
    EXPECT_EQ(through.front(), 0);
    EXPECT_EQ(through.back(), 120);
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
}
