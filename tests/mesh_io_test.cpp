#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include "core/error.h"
#include "core/mesh/mesh_io.h"

using namespace bfree;

namespace {
const char* kSquareObj = "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";

std::string error_of(const std::string& name, const std::string& text) {
    try {
        read_mesh_from_string(name, text);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(MeshIo, ObjQuadIsFanTriangulatedWithUvs) {
    const MeshFile m = read_mesh_from_string("sq.obj", kSquareObj);
    EXPECT_EQ(m.mesh.num_vertices(), 4);
    EXPECT_EQ(m.mesh.num_faces(), 2);
    EXPECT_EQ(m.polygons_triangulated, 1);
    ASSERT_EQ(m.FUV.rows(), 2);
    EXPECT_EQ(m.FUV.row(1), Eigen::RowVector3i(0, 2, 3));
    EXPECT_DOUBLE_EQ(m.UV(2, 1), 1.0);
}

// An L-shaped hexagon in the plane z = 0, its notch at corner 4: the fan from corner 0 would
// put triangle (0, 3, 4) over the notch, facing down. Ear clipped, its 4 triangles face up and
// cover the L's area (3) once.
TEST(MeshIo, ConcavePolygonIsEarClipped) {
    const MeshFile m = read_mesh_from_string(
        "l.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 2 3 4 5 6 1\n");
    ASSERT_EQ(m.mesh.num_faces(), 4);
    EXPECT_EQ(m.polygons_triangulated, 1);
    double area = 0.0;
    for (int f = 0; f < 4; ++f) {
        const Eigen::RowVector3d a = m.mesh.V.row(m.mesh.F(f, 0)), b = m.mesh.V.row(m.mesh.F(f, 1)) - a,
                                 c = m.mesh.V.row(m.mesh.F(f, 2)) - a;
        const double z = (b.x() * c.y() - b.y() * c.x()) / 2.0;
        EXPECT_GT(z, 0.0) << "triangle " << f;
        area += z;
    }
    EXPECT_DOUBLE_EQ(area, 3.0);
}

// Two squares meeting at a corner, listed as one 8-gon with two vertices at (1, 1): no ear
// clipping keeps its triangles facing one way (one had come out reversed, the flat mesh a clean
// disk); refused with its line, as a polygon repeating a vertex is.
TEST(MeshIo, SelfTouchingPolygonIsRefused) {
    const std::string pinch = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 1 0\nv 2 2 0\nv 1 2 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4 5 6 7 8\n";
    EXPECT_EQ(error_of("p.obj", pinch),
              "p.obj: polygon of 8 corners crosses or touches itself in its plane (no triangulation of it keeps every "
              "triangle facing one way); split it into simple polygons (line 9)");
    // A polygon on a line has no plane: it keeps its fan, whose zero-area triangles the mesh
    // checks name (require_clean).
    const MeshFile line = read_mesh_from_string("l.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 1 2 3\n");
    EXPECT_EQ(line.mesh.num_faces(), 2);
}

TEST(MeshIo, ObjNegativeIndicesAreRelative) {
    const MeshFile m = read_mesh_from_string("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
    EXPECT_EQ(m.mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(MeshIo, OffVariantsWithCommentsAndColours) {
    const std::string off = "OFF\n# comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3\n";
    EXPECT_EQ(read_mesh_from_string("a.off", off).mesh.num_faces(), 2);
    const std::string coff = "COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n";
    EXPECT_EQ(read_mesh_from_string("a.off", coff).mesh.num_vertices(), 3);
    const std::string hom = "4OFF\n3 1 0\n0 0 0 1\n2 0 0 2\n0 4 0 2\n3 0 1 2\n";
    EXPECT_DOUBLE_EQ(read_mesh_from_string("a.off", hom).mesh.V(2, 1), 2.0);
    const std::string noff = "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2\n";
    EXPECT_NE(error_of("a.off", noff).find("fewer corners"), std::string::npos);
}

TEST(MeshIo, PlyAsciiAndBinaryAgree) {
    const std::string ascii =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    std::string bin =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
        "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const double v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    bin.append(reinterpret_cast<const char*>(v), sizeof v);
    bin.push_back(3);
    const int idx[3] = {0, 1, 2};
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    const MeshFile a = read_mesh_from_string("a.ply", ascii), b = read_mesh_from_string("b.ply", bin);
    EXPECT_EQ(a.mesh.V, b.mesh.V);
    EXPECT_EQ(a.mesh.F, b.mesh.F);
    EXPECT_NE(error_of("c.ply", bin.substr(0, bin.size() - 5)).find("ends inside"), std::string::npos);
}

// ASCII PLY integers must be integers of their type: "3.7" had become index 3, a NaN index
// "vertex -9223372036854775808".
TEST(MeshIo, PlyIntegersAreIntegers) {
    const std::string head =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar ";
    const std::string verts = "end_header\n0 0 0\n1 0 0\n0 1 0\n";
    EXPECT_EQ(error_of("a.ply", head + "int vertex_indices\n" + verts + "3 0 1.5 2\n"), "a.ply: PLY integer property has '1.5'");
    EXPECT_EQ(error_of("a.ply", head + "int vertex_indices\n" + verts + "3.9 0 1 2\n"), "a.ply: PLY integer property has '3.9'");
    EXPECT_EQ(error_of("a.ply", head + "uchar vertex_indices\n" + verts + "3 0 1 256\n"), "a.ply: PLY integer property has '256'");
    EXPECT_EQ(error_of("a.ply", head + "float vertex_indices\n" + verts + "3 0 nan 2\n"), "a.ply: face index nan is not a vertex number");
    EXPECT_EQ(error_of("a.ply", head + "float vertex_indices\n" + verts + "3 0 1 2\n"), "");  // whole floats are fine
}

// A polygon that comes back to a corner fans into triangles folded over each other.
TEST(MeshIo, PolygonRepeatingACornerIsRefused) {
    const std::string off = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 1 2 3 1\n";
    EXPECT_EQ(error_of("p.off", off), "p.off: polygon of 5 corners repeats vertex 1 (line 7)");
    EXPECT_EQ(error_of("p.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4 2\n"),
              "p.obj: polygon of 5 corners repeats vertex 2 (line 5)");
    // The same corner twice in a row is a triangle stored as a quad: read as the triangle.
    const MeshFile quad = read_mesh_from_string("q.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3 3/3\n");
    ASSERT_EQ(quad.mesh.num_faces(), 1);
    EXPECT_EQ(quad.mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
    EXPECT_EQ(quad.FUV.row(0), Eigen::RowVector3i(0, 1, 2));
    EXPECT_EQ(read_mesh_from_string("w.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n").mesh.num_faces(), 1);
}

TEST(MeshIo, StlAsciiAndBinaryWeldVertices) {
    const std::string ascii =
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    EXPECT_EQ(read_mesh_from_string("a.stl", ascii).mesh.num_vertices(), 4);
    EXPECT_EQ(read_mesh_from_string("z.stl", ascii + "\x1a\n").mesh.num_faces(), 2);  // a DOS trailer after endsolid
    // Cut after its first facet: refused, where it had loaded as a one-triangle mesh.
    EXPECT_NE(error_of("cut.stl", ascii.substr(0, ascii.find("endfacet") + 9)).find("ends without 'endsolid' (truncated?)"),
              std::string::npos);
    std::string bin(80, ' ');
    const uint32_t n = 2;
    bin.append(reinterpret_cast<const char*>(&n), 4);
    const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tris) {
        bin.append(reinterpret_cast<const char*>(t), sizeof t);
        bin.append(2, '\0');
    }
    const MeshFile b = read_mesh_from_string("b.stl", bin);
    EXPECT_EQ(b.mesh.num_vertices(), 4);
    EXPECT_EQ(b.mesh.num_faces(), 2);
    // A writer's -0 is the same corner as 0: welded, else the two triangles had come apart.
    std::string signed_zero = ascii;
    const size_t second = signed_zero.find("vertex 0 0 0", signed_zero.find("endfacet"));
    signed_zero.replace(second, 12, "vertex -0 0 -0");
    const MeshFile z = read_mesh_from_string("z.stl", signed_zero);
    EXPECT_EQ(z.mesh.num_vertices(), 4);
    EXPECT_EQ(std::signbit(z.mesh.V(0, 0)), false);
    // Keywords in capitals (as some exporters write them) read the same; a line that is no
    // keyword is refused (a capital solid before a lower-case one had lost its faces silently).
    std::string upper = ascii;
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    EXPECT_EQ(read_mesh_from_string("u.stl", upper).mesh.num_faces(), 2);
    EXPECT_EQ(read_mesh_from_string("two.stl", upper + ascii).mesh.num_faces(), 4);
    // Nor does anything between a second solid and its first facet pass unseen.
    EXPECT_NE(error_of("second.stl", ascii + "solid b\nvertx 0 0 0\n" + ascii.substr(8)).find("'vertx' is no ASCII STL keyword"),
              std::string::npos);
    // A loop without its endloop: refused where the facet had been dropped unseen.
    std::string open_loop = ascii;
    open_loop.erase(open_loop.find("endloop\n"), 8);
    EXPECT_NE(error_of("open.stl", open_loop).find("'endfacet' inside a loop (its endloop missing) (line 7)"), std::string::npos)
        << error_of("open.stl", open_loop);
    std::string typo = ascii;
    typo.replace(typo.find("vertex 1 0 0"), 6, "vertx ");
    EXPECT_NE(error_of("typo.stl", typo).find("'vertx' is no ASCII STL keyword (line 5)"), std::string::npos) << error_of("typo.stl", typo);
}

// A UTF-8 byte order mark before the first line is skipped: in an OBJ it had hidden the first
// vertex, and every face pointed one vertex on.
TEST(MeshIo, ByteOrderMarkIsSkipped) {
    const std::string bom = "\xEF\xBB\xBF";
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 9 9 9\nf 1 2 3\n";
    const MeshFile o = read_mesh_from_string("b.obj", bom + obj);
    EXPECT_EQ(o.mesh.V, read_mesh_from_string("p.obj", obj).mesh.V);
    EXPECT_TRUE(o.notes.empty());
    // Elsewhere in an OBJ (or any line with no OBJ keyword: "F 1 2 3") the line is skipped, as OBJ
    // readers do, and said in a note, not lost unseen.
    const MeshFile mid = read_mesh_from_string("m.obj", obj + bom + "f 1 3 4\nF 2 3 4\nvn 0 0 1\ng part\n");
    ASSERT_EQ(mid.notes.size(), 1u);
    EXPECT_EQ(mid.notes[0], "2 lines with no OBJ keyword skipped (first: line 6 '" + bom + "f')");
    const std::string stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid t\n";
    EXPECT_EQ(read_mesh_from_string("b.stl", bom + stl).mesh.num_faces(), 1);
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_EQ(read_mesh_from_string("b.ply", bom + ply).mesh.num_faces(), 1);
}

// A device never ends: refused by what it is (a link named .off to /dev/zero had read as
// "file is empty").
TEST(MeshIo, DevicesAreRefused) {
    const std::string link = std::string(::testing::TempDir()) + "/bfree_zero_link.off";
    std::remove(link.c_str());
    ASSERT_EQ(symlink("/dev/zero", link.c_str()), 0);
    try {
        read_mesh(link);
        ADD_FAILURE() << "read";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), link + ": is a device, not a mesh file");
    }
    std::remove(link.c_str());
}

TEST(MeshIo, BadFilesNameFileLineAndProblem) {
    EXPECT_NE(error_of("x.obj", "").find("x.obj: file is empty"), std::string::npos);
    EXPECT_NE(error_of("x.xyz", "v 0 0 0").find("unknown mesh extension"), std::string::npos);
    EXPECT_NE(error_of("x.obj", "v 0 0 0\nv 1 0\n").find("line 2"), std::string::npos);
    EXPECT_NE(error_of("x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").find("references vertex"), std::string::npos);
    EXPECT_NE(error_of("x.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n").find("file ends after 2 of 3 vertices"), std::string::npos);
    EXPECT_NE(error_of("x.off", "\x7f" "ELF garbage\n").find("missing OFF header (got '?ELF')"), std::string::npos);
    // Binary junk is not quoted byte for byte into the message (a terminal or the viewer's alert).
    EXPECT_NE(error_of("x.off", std::string("\x89\x01\x02\x03\xff\xfe\x10\x11 x\n")).find("missing OFF header (got binary data)"),
              std::string::npos);
    EXPECT_NE(error_of("x.off", "OFF\n3 1 0\n0 0 " + std::string(60, '7') + "x\n").find("got '" + std::string(40, '7') + "...'"),
              std::string::npos);
    EXPECT_NE(error_of("x.obj", "v 0 0 0\n").find("no faces"), std::string::npos);
    EXPECT_NE(error_of("x.stl", "garbage").find("neither ascii STL"), std::string::npos);
    EXPECT_THROW(read_mesh("/nonexistent/dir/mesh.obj"), IoError);
}

TEST(MeshIo, NonFiniteCoordinatesAreReadForInspection) {
    const MeshFile m = read_mesh_from_string("n.obj", "v nan 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
    EXPECT_FALSE(m.mesh.V.allFinite());
}
