#include "core/mesh/triangulate_polygon.h"

#include <cmath>

#include <Eigen/Dense>

namespace bfree {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// The corners in the plane through them (Newell's normal), counter-clockwise about it; empty
// where there is no normal.
std::vector<Vec2> projected(const std::vector<std::array<double, 3>>& corners) {
    const int n = int(corners.size());
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
        const auto& p = corners[k];
        const auto& q = corners[(k + 1) % n];
        normal += Eigen::Vector3d((p[1] - q[1]) * (p[2] + q[2]), (p[2] - q[2]) * (p[0] + q[0]), (p[0] - q[0]) * (p[1] + q[1]));
    }
    std::vector<Vec2> out(n);
    if (!(normal.norm() > 0.0)) return {};
    normal.normalize();
    const Eigen::Vector3d a = normal.unitOrthogonal(), b = normal.cross(a);
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p(corners[k][0], corners[k][1], corners[k][2]);
        out[k] = Vec2(p.dot(a), p.dot(b));
    }
    return out;
}

bool convex(const std::vector<Vec2>& p) {
    const int n = int(p.size());
    for (int k = 0; k < n; ++k)
        if (!(cross(p[(k + n - 1) % n], p[k], p[(k + 1) % n]) > 0.0)) return false;
    return true;
}

bool inside_or_on(const Vec2& x, const Vec2& a, const Vec2& b, const Vec2& c) {
    return cross(a, b, x) >= 0.0 && cross(b, c, x) >= 0.0 && cross(c, a, x) >= 0.0;
}

// Whether corner `k` of the remaining ring is an ear: convex, and no other remaining corner in
// or on its triangle (one at the position of its own corners too: a pinch).
bool is_ear(const std::vector<Vec2>& p, const std::vector<int>& ring, size_t k) {
    const size_t m = ring.size();
    const int i = ring[(k + m - 1) % m], j = ring[k], l = ring[(k + 1) % m];
    if (!(cross(p[i], p[j], p[l]) > 0.0)) return false;
    for (int r : ring)
        if (r != i && r != j && r != l && inside_or_on(p[r], p[i], p[j], p[l])) return false;
    return true;
}

}  // namespace

PolygonTriangles triangulate_polygon(const std::vector<std::array<double, 3>>& corners) {
    const int n = int(corners.size());
    PolygonTriangles out;
    const std::vector<Vec2> p = projected(corners);
    std::vector<int> ring(n);
    for (int k = 0; k < n; ++k) ring[k] = k;
    if (!p.empty() && n <= kMaxEarClippedCorners && !convex(p)) {
        size_t k = 0;
        while (ring.size() > 3) {
            // From the ear before the last one cut: the corners before it were no ears then, and
            // only the cut's two neighbours changed.
            size_t tried = 0;
            while (tried < ring.size() && !is_ear(p, ring, k)) k = (k + 1) % ring.size(), ++tried;
            if (tried == ring.size()) break;  // not simple in its plane: the rest as a fan
            const size_t m = ring.size();
            out.triangles.push_back({ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]});
            ring.erase(ring.begin() + std::ptrdiff_t(k));
            k = (k + ring.size() - 1) % ring.size();
        }
    }
    for (size_t k = 1; k + 1 < ring.size(); ++k) out.triangles.push_back({ring[0], ring[k], ring[k + 1]});
    if (!p.empty())
        for (const auto& t : out.triangles) out.flat = out.flat && !(cross(p[t[0]], p[t[1]], p[t[2]]) < 0.0);
    return out;
}

}  // namespace bfree
