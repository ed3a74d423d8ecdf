#include "core/mesh/shapes.h"

#include <cmath>
#include <map>
#include <vector>

namespace bfree {
namespace {

Mesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f) {
    Mesh m;
    m.V.resize(v.size(), 3);
    for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = v[i];
    m.F.resize(f.size(), 3);
    for (size_t i = 0; i < f.size(); ++i) m.F.row(i) = f[i];
    return m;
}

// Quads between consecutive rows of a (rows+1) x cols vertex lattice, columns wrapping if asked.
// `flip` reverses the winding (for lattices whose rows run outwards, as in the disk).
void lattice_faces(int rows, int cols, bool wrap, int offset, std::vector<Eigen::Vector3i>& f, bool flip = false) {
    const int stride = wrap ? cols : cols + 1;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int a = offset + r * stride + c, b = offset + r * stride + (wrap ? (c + 1) % cols : c + 1);
            const int d = a + stride, e = b + stride;
            if (flip) {
                f.push_back({a, e, b});
                f.push_back({a, d, e});
            } else {
                f.push_back({a, b, e});
                f.push_back({a, e, d});
            }
        }
}

}  // namespace

Mesh grid(int nx, int ny, double w, double h) {
    std::vector<Eigen::Vector3d> v;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) v.push_back({w * i / nx, h * j / ny, 0.0});
    std::vector<Eigen::Vector3i> f;
    lattice_faces(ny, nx, false, 0, f);
    return from_lists(v, f);
}

Mesh disk(int rings, int sectors) {
    std::vector<Eigen::Vector3d> v{{0, 0, 0}};
    for (int r = 1; r <= rings; ++r)
        for (int s = 0; s < sectors; ++s) {
            const double t = 2 * M_PI * s / sectors, rad = double(r) / rings;
            v.push_back({rad * std::cos(t), rad * std::sin(t), 0.0});
        }
    std::vector<Eigen::Vector3i> f;
    for (int s = 0; s < sectors; ++s) f.push_back({0, 1 + s, 1 + (s + 1) % sectors});
    lattice_faces(rings - 1, sectors, true, 1, f, true);
    return from_lists(v, f);
}

Mesh hemisphere(int rings, int sectors) {
    Mesh m = disk(rings, sectors);
    for (int i = 0; i < m.num_vertices(); ++i) {
        const double rad = m.V.row(i).head<2>().norm();
        const double polar = rad * M_PI / 2;  // equal spacing in latitude
        const double scale = rad > 0 ? std::sin(polar) / rad : 0.0;
        m.V.row(i) << m.V(i, 0) * scale, m.V(i, 1) * scale, std::cos(polar);
    }
    return m;
}

Mesh open_cylinder(int rings, int sectors, double height) {
    std::vector<Eigen::Vector3d> v;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < sectors; ++s) {
            const double t = 2 * M_PI * s / sectors;
            v.push_back({std::cos(t), std::sin(t), height * r / rings});
        }
    std::vector<Eigen::Vector3i> f;
    lattice_faces(rings, sectors, true, 0, f);
    return from_lists(v, f);
}

Mesh icosphere(int subdivisions) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& p : v) p.normalize();
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back((v[a] + v[b]).normalized());
            return mid[key] = int(v.size()) - 1;
        };
        std::vector<Eigen::Vector3i> next;
        for (const auto& tri : f) {
            const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
            next.push_back({tri[0], a, c});
            next.push_back({tri[1], b, a});
            next.push_back({tri[2], c, b});
            next.push_back({a, b, c});
        }
        f = next;
    }
    return from_lists(v, f);
}

Mesh torus(int n, int m, double R, double r) {
    std::vector<Eigen::Vector3d> v;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
            v.push_back({(R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w)});
        }
    std::vector<Eigen::Vector3i> f;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const int a = i * m + j, b = ((i + 1) % n) * m + j, c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
            f.push_back({a, b, c});
            f.push_back({a, c, d});
        }
    return from_lists(v, f);
}

}  // namespace bfree
