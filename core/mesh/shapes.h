#pragma once
// Analytic test meshes, counter-clockwise seen from outside (+z for planar ones).
#include "core/mesh/mesh.h"

namespace bfree {

// Planar nx by ny quads (2 triangles each) over [0,w] x [0,h], z = 0.
Mesh grid(int nx, int ny, double w = 1.0, double h = 1.0);

// Planar unit disk: a centre vertex and `rings` rings of `sectors` vertices.
Mesh disk(int rings, int sectors);

// Unit hemisphere (z >= 0) with the same connectivity as disk(): open at the equator.
Mesh hemisphere(int rings, int sectors);

// Open cylinder of radius 1 and given height: `rings` + 1 circles of `sectors` vertices.
Mesh open_cylinder(int rings, int sectors, double height);

// Closed unit sphere from a subdivided icosahedron (20 * 4^subdivisions faces).
Mesh icosphere(int subdivisions);

// Closed torus with radii R > r, n by m quads split in two.
Mesh torus(int n, int m, double R = 1.0, double r = 0.4);

}  // namespace bfree
