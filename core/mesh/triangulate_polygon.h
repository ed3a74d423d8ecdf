#pragma once
// A file's polygon (more than three corners) as triangles that do not overlap: a fan where the
// polygon is convex in its plane, ear clipping where it is not (a fan of an L-shaped hexagon
// from a corner next to the notch folds a triangle over the others, which no triangle check sees).
#include <array>
#include <vector>

namespace bfree {

// corners: the polygon's positions in order (#corners >= 3). Returns #corners - 2 triangles of
// corner indices (0-based into `corners`), oriented as the polygon. The plane is the best fit
// of Newell's normal; a polygon that is not simple there (its edges cross) or has over
// kMaxEarClippedCorners corners keeps its fan past the first corner no ear is found at.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<std::array<double, 3>>& corners);

constexpr int kMaxEarClippedCorners = 1000;  // ear clipping is quadratic in the corners

}  // namespace bfree
