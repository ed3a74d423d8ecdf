#include <gtest/gtest.h>

#include "core/error.h"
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
    // Boundary vertices follow the boundary curve: a planar disk stays planar.
    EXPECT_LT(loop_subdivide(disk(3, 10)).V.col(2).cwiseAbs().maxCoeff(), 1e-15);
}
