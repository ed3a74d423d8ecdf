#pragma once
// A file's polygon (more than three corners) as triangles that do not overlap: a fan where the
// polygon is convex in its plane, ear clipping where it is not (a fan of an L-shaped hexagon
// from a corner next to the notch folds a triangle over the others, which no triangle check sees).
#include <array>
#include <vector>

namespace bfree {

struct PolygonTriangles {
    std::vector<std::array<int, 3>> triangles;  // #corners - 2, corner indices, oriented as the polygon
    // No triangle faces the other way in the polygon's plane. False for a polygon that crosses or
    // touches itself there (two squares meeting at a corner, listed as one 8-gon), whose ears
    // run out and whose fan then folds.
    bool flat = true;
};

// corners: the polygon's positions in order (#corners >= 3). The plane is the best fit of
// Newell's normal (a polygon without one, all corners on a line, keeps its fan: its triangles
// have no area, which the mesh checks name). Over kMaxEarClippedCorners corners, the fan.
PolygonTriangles triangulate_polygon(const std::vector<std::array<double, 3>>& corners);

constexpr int kMaxEarClippedCorners = 1000;  // ear clipping is cubic in the corners at worst

}  // namespace bfree
