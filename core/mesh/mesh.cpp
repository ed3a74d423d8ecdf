#include "core/mesh/mesh.h"

#include <cmath>

#include <Eigen/Geometry>
#include <algorithm>

namespace bfree {

double face_area(const Mesh& mesh, int f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0));
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1));
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2));
    return 0.5 * (b - a).cross(c - a).norm();
}

double distance(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b) { return safe_norm(b - a); }

double longest_edge(const Mesh& mesh, int f) {
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
        longest = std::max(longest, distance(mesh.V.row(mesh.F(f, k)), mesh.V.row(mesh.F(f, (k + 1) % 3))));
    return longest;
}

double surface_area(const Mesh& mesh) {
    double total = 0.0;
    for (int f = 0; f < mesh.num_faces(); ++f) total += face_area(mesh, f);
    return total;
}

double bounding_diagonal(const Mesh& mesh) {
    if (mesh.V.rows() == 0) return 0.0;
    return distance(mesh.V.colwise().minCoeff(), mesh.V.colwise().maxCoeff());
}

}  // namespace bfree
