#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/mesh/mesh_io.h"
#include "core/mesh/shapes.h"
#include "core/mesh/validate.h"
#include "tests/test_util.h"

using namespace bfree;
using bfree::test::finned_grid;

TEST(Validate, AnalyticShapesHaveTheirTopology) {
    const MeshReport d = inspect(disk(4, 12));
    EXPECT_TRUE(d.is_disk());
    EXPECT_EQ(d.euler_characteristic, 1);
    ASSERT_EQ(d.boundary_loops.size(), 1u);
    EXPECT_NEAR(d.boundary_loops[0].length, 12 * 2 * std::sin(M_PI / 12), 1e-12);
    const MeshReport c = inspect(open_cylinder(3, 16, 2.0));
    EXPECT_EQ(c.boundary_loops.size(), 2u);
    EXPECT_EQ(c.genus, 0);
    EXPECT_EQ(c.topology(), "annulus (disk with 1 hole)");
    const MeshReport s = inspect(icosphere(2));
    EXPECT_TRUE(s.boundary_loops.empty());
    EXPECT_EQ(s.euler_characteristic, 2);
    const MeshReport t = inspect(torus(12, 8));
    EXPECT_EQ(t.genus, 1);
    EXPECT_EQ(t.topology(), "closed genus 1");
    EXPECT_TRUE(t.is_manifold());
    EXPECT_EQ(t.openmesh_rejected_faces, 0);
}

TEST(Validate, DefectsAreCountedAndRefused) {
    const Mesh m = finned_grid();
    MeshReport r = inspect(m);
    EXPECT_EQ(r.non_manifold_edges, 1);
    EXPECT_GE(r.openmesh_rejected_faces, 1);
    EXPECT_THROW(require_clean(r, "fin.obj"), InvalidInputError);

    Mesh bowtie;  // two triangles sharing only vertex 0
    bowtie.V.resize(5, 3);
    bowtie.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
    bowtie.F.resize(2, 3);
    bowtie.F << 0, 1, 2, 0, 3, 4;
    r = inspect(bowtie);
    EXPECT_EQ(r.non_manifold_vertices, 1);
    EXPECT_EQ(r.components, 1);

    Mesh dup = grid(1, 1);
    dup.F.conservativeResize(3, 3);
    dup.F.row(2) = dup.F.row(0);
    dup.V.conservativeResize(5, 3);
    dup.V.row(4) << 9, 9, std::nan("");
    r = inspect(dup);
    EXPECT_EQ(r.duplicate_faces, 1);
    EXPECT_EQ(r.unreferenced_vertices, 1);
    EXPECT_EQ(r.non_finite_vertices, 1);

    Mesh flat = grid(1, 1);
    flat.V.row(2) << 0.5, 0.0, 0.0;  // collapse a triangle onto a line
    flat.V.row(3) << 0.0, 0.0, 0.0;
    r = inspect(flat);
    EXPECT_GE(r.zero_area_faces, 1);
}

namespace {
std::string refusal_of(const MeshFile& file) {
    try {
        require_clean(inspect(file.mesh), "m", file.origin);
    } catch (const InvalidInputError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

// A defect is named where the file has it: its line, or its face before triangulation
// (the triangles' numbers had been given, one per quad half).
TEST(Validate, DefectsAreNamedAsInTheFile) {
    const std::string quads = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n# two quads, the second twice\n"
                              "f 1 2 3 4\nf 2 5 6 3\nf 2 5 6 3\n";
    EXPECT_EQ(refusal_of(read_mesh_from_string("q.obj", quads)), "m: 1 duplicate face (first: line 10)");
    const MeshFile off = read_mesh_from_string("z.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                                                        "4 0 1 2 3\n3 1 4 2\n3 0 1 4\n");
    EXPECT_EQ(refusal_of(off), "m: 1 zero-area face (first: line 10)");
    MeshFile binary = read_mesh_from_string("q.obj", quads);
    binary.origin.face_line.clear();  // as from a binary PLY
    EXPECT_EQ(refusal_of(binary),
              "m: 1 duplicate face (first: face 2 of the file (counting from 0; triangle 4 after triangulation))");
    const MeshFile bowtie = read_mesh_from_string("b.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
    EXPECT_EQ(refusal_of(bowtie), "m: 1 non-manifold vertex (first: line 1)");
    Mesh plain = grid(1, 1);  // no file: the triangle's number
    plain.F.conservativeResize(3, 3);
    plain.F.row(2) = plain.F.row(1);
    MeshFile no_file;
    no_file.mesh = plain;
    EXPECT_EQ(refusal_of(no_file), "m: 1 duplicate face (first: face 2 (counting from 0))");
}

TEST(Validate, TopologyErrorsSayWhatToDo) {
    try {
        require_disk(inspect(icosphere(1)), "ball.off");
        FAIL();
    } catch (const TopologyError& e) {
        EXPECT_NE(std::string(e.what()).find("ball.off: mesh is closed (genus 0); give a cut"), std::string::npos);
    }
    EXPECT_THROW(require_disk(inspect(open_cylinder(2, 8, 1.0)), "tube.obj"), TopologyError);
    EXPECT_NO_THROW(require_disk(inspect(open_cylinder(2, 8, 1.0)), "tube.obj", true));
    EXPECT_NO_THROW(require_disk(inspect(disk(2, 8)), "disk.obj"));
}

#include "core/mesh/loop_subdivide.h"

TEST(LoopSubdivide, QuadruplesFacesAndKeepsTopology) {
    for (const Mesh& m : {disk(3, 10), torus(10, 6), open_cylinder(3, 12, 1.0)}) {
        const MeshReport before = inspect(m);
        const Mesh s = loop_subdivide(m);
        const MeshReport after = inspect(s);
        EXPECT_EQ(s.num_faces(), 4 * m.num_faces());
        EXPECT_EQ(after.topology(), before.topology());
        EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
        EXPECT_TRUE(after.is_manifold());
    }
}

TEST(LoopSubdivide, MovesVerticesByLoopsRules) {
    // A hexagon fan: its centre (valence 6) raised to z = 1, the ring on the unit circle.
    Mesh m;
    m.V.resize(7, 3);
    m.F.resize(6, 3);
    m.V.row(0) << 0, 0, 1;
    for (int k = 0; k < 6; ++k) {
        m.V.row(1 + k) << std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0;
        m.F.row(k) << 0, 1 + k, 1 + (k + 1) % 6;
    }
    const Mesh s = loop_subdivide(m);
    ASSERT_EQ(s.num_vertices(), 7 + 12);
    auto ring = [&](int k) { return Eigen::RowVector3d(m.V.row(1 + (k + 6) % 6)); };
    const Eigen::RowVector3d centre = m.V.row(0);
    // Even vertices: interior beta = 1/16 at valence 6 (the ring sums to 0), boundary 3/4, 1/8, 1/8.
    EXPECT_LT((s.V.row(0) - Eigen::RowVector3d(0, 0, 0.625)).norm(), 1e-12);
    for (int k = 0; k < 6; ++k)
        EXPECT_LT((s.V.row(1 + k) - (0.75 * ring(k) + 0.125 * (ring(k - 1) + ring(k + 1)))).norm(), 1e-12);
    // Odd vertices, in whatever order the edges come: 3/8 of an interior edge's ends and 1/8 of
    // its opposite corners; a boundary edge's midpoint.
    auto made = [&](const Eigen::RowVector3d& p) {
        for (int v = 7; v < s.num_vertices(); ++v)
            if ((s.V.row(v) - p).norm() < 1e-12) return true;
        return false;
    };
    for (int k = 0; k < 6; ++k) {
        EXPECT_TRUE(made(0.375 * (centre + ring(k)) + 0.125 * (ring(k - 1) + ring(k + 1)))) << k;
        EXPECT_TRUE(made(0.5 * (ring(k) + ring(k + 1)))) << k;
    }
}

// Lengths at any scale: norm() squares, and at 1e-170 gave 0 (1e300: inf); NaN stays NaN
// (a scaled norm by maxCoeff had dropped it).
TEST(Mesh, DistanceAtAnyScaleKeepsNan) {
    const Eigen::RowVector3d o(0, 0, 0);
    for (const double s : {1.0, 1e-170, 1e-300, 1e300})
        EXPECT_NEAR(distance(o, Eigen::RowVector3d(3 * s, 4 * s, 0)) / s, 5.0, 1e-14) << s;
    EXPECT_EQ(distance(o, Eigen::RowVector3d(0.3, 0.4, 1.2)), Eigen::RowVector3d(0.3, 0.4, 1.2).norm());  // same bits
    EXPECT_TRUE(std::isnan(distance(o, Eigen::RowVector3d(0, NAN, 0))));
    EXPECT_TRUE(std::isnan(distance(o, Eigen::RowVector3d(INFINITY, NAN, 0))));
    EXPECT_EQ(distance(o, Eigen::RowVector3d(-INFINITY, 1, 0)), INFINITY);
}

// A mesh under 1e-300 across is refused with its size (at 1e-320 its coordinates are subnormal:
// the map was written with a texture scale of inf); 1e-299 is kept.
TEST(Validate, MeshesTooSmallToRepresentAreRefused) {
    Mesh m = grid(2, 2);
    m.V *= 1e-320;
    try {
        require_clean(inspect(m), "m", FileOrigin{});
        FAIL() << "a subnormal mesh was taken";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("m: mesh is 1.41e-320 across, under 1e-300"), std::string::npos) << e.what();
    }
    Mesh small = grid(2, 2);
    small.V *= 1e-299;
    EXPECT_NO_THROW(require_clean(inspect(small), "m", FileOrigin{}));
}

// Pieces that share their positions are a triangle soup, which welding makes one surface; apart,
// they are to be split. Each message says which (an OBJ soup had been told to split the file).
TEST(Validate, SoupIsToldToWeldPiecesToSplit) {
    Mesh soup;
    soup.V.resize(6, 3);
    soup.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0;
    soup.F.resize(2, 3);
    soup.F << 0, 1, 2, 3, 4, 5;
    const MeshReport r = inspect(soup);
    EXPECT_EQ(r.components, 2);
    EXPECT_EQ(r.coincident_vertices, 4);
    EXPECT_NE(r.pieces_text().find("4 of its 6 vertices sit where another one does"), std::string::npos) << r.pieces_text();
    soup.V.row(3) << 5, 0, 0;  // the second triangle moved away from the first
    soup.V.row(4) << 6, 1, 0;
    soup.V.row(5) << 5, 1, 0;
    const MeshReport apart = inspect(soup);
    EXPECT_EQ(apart.coincident_vertices, 0);
    EXPECT_NE(apart.pieces_text().find("(split the file)"), std::string::npos) << apart.pieces_text();
    EXPECT_THROW(require_disk(apart, "two.obj"), TopologyError);
}
