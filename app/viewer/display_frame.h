#pragma once
// Positions as drawn: the mesh's box centred at 0 and scaled by a power of two to about 1, so
// that a mesh 1e-12 or 1e149 across draws as a unit one does (GL's floats and the cameras'
// limits had shown nothing, a dot or a black square). Each stage's UV map has its own frame
// (the circle stage's unit disk beside free stages at the mesh's scale). Only drawing and
// picking use them; every number shown comes from the maps themselves.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/mesh.h"

namespace bfree::viewer {

struct DisplayFrame {
    Eigen::RowVector3d center = Eigen::RowVector3d::Zero();
    double scale = 1.0;  // a power of two: scaling loses no bits

    glm::vec3 point(const RowMatrix3d& V, int i) const {
        const Eigen::RowVector3d p = (V.row(i) - center) * scale;
        return glm::vec3(float(p.x()), float(p.y()), float(p.z()));
    }
    glm::vec2 uv(const RowMatrix2d& UV, int i) const {
        return glm::vec2(float((UV(i, 0) - center.x()) * scale), float((UV(i, 1) - center.y()) * scale));
    }
};

// Which vertices a face uses (#V entries, 1 where one does): an unused vertex far away had
// shrunk the mesh to a dot in its 3D fit.
inline std::vector<char> referenced_vertices(const Mesh& mesh) {
    std::vector<char> used(size_t(mesh.num_vertices()), 0);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
        for (int c = 0; c < 3; ++c) used[size_t(mesh.F(f, c))] = 1;
    return used;
}

// The frame of X's finite rows (#X by 2 or 3), of those `used` marks where given.
template <typename Matrix>
DisplayFrame display_frame(const Matrix& X, const std::vector<char>& used = {}) {
    Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY), hi = -lo;
    for (Eigen::Index i = 0; i < X.rows(); ++i)
        if (X.row(i).allFinite() && (used.empty() || used[size_t(i)]))
            for (Eigen::Index c = 0; c < X.cols(); ++c) lo[c] = std::min(lo[c], X(i, c)), hi[c] = std::max(hi[c], X(i, c));
    if (X.cols() == 2) lo.z() = hi.z() = 0;
    DisplayFrame frame;
    if (!(lo.array() <= hi.array()).all()) return frame;
    frame.center = 0.5 * lo + 0.5 * hi;  // halves first: lo + hi overflows at 1e308
    const double extent = (hi - lo).maxCoeff();
    if (extent > 0 && std::isfinite(extent)) frame.scale = std::ldexp(1.0, -std::ilogb(extent));
    return frame;
}

}  // namespace bfree::viewer
