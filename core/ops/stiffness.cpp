#include "core/ops/stiffness.h"

#include "core/error.h"
#include "core/parallel.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace bfree {

Eigen::Matrix3d cot_stiffness(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& p2) {
    Eigen::Matrix3d E;
    E.row(0) = p2 - p1;
    E.row(1) = p0 - p2;
    E.row(2) = p1 - p0;
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    return E * E.transpose() / (4.0 * area);
}

Eigen::Matrix3d tensor_stiffness(const Matrix32d& x, const Eigen::Matrix2d& M) {
    Matrix32d E;
    E.row(0) = x.row(2) - x.row(1);
    E.row(1) = x.row(0) - x.row(2);
    E.row(2) = x.row(1) - x.row(0);
    Matrix32d Eperp;  // e_perp = (-e_y, e_x)
    Eperp.col(0) = -E.col(1);
    Eperp.col(1) = E.col(0);
    const double area = 0.5 * std::abs(E(2, 0) * (-E(1, 1)) - E(2, 1) * (-E(1, 0)));
    return Eperp * M * Eperp.transpose() / (4.0 * area);
}

AssemblyPattern::AssemblyPattern(const RowMatrix3i& F, int num_vertices)
    : faces_(static_cast<int>(F.rows())), pattern_(num_vertices, num_vertices) {
    // Entry e = 9 f + 3 b + a is K[f](a, b) at (F(f, a), F(f, b)). A counting sort buckets the
    // entries by column; each column then sorts its keys (row, e), and runs of one row become
    // one stored entry. The columns are independent, so they run in parallel.
    const int n = num_vertices, nf = faces_;
    if (int64_t(nf) * 9 > std::numeric_limits<int>::max())
        throw InvalidInputError("AssemblyPattern: more than 238 million faces");
    std::vector<int> start(n + 1, 0);
    for (int f = 0; f < nf; ++f)
        for (int b = 0; b < 3; ++b) start[F(f, b) + 1] += 3;
    for (int v = 0; v < n; ++v) start[v + 1] += start[v];
    std::vector<int64_t> key(start[n]);  // row << 32 | e
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
        for (int b = 0; b < 3; ++b)
            for (int a = 0; a < 3; ++a)
                key[fill[F(f, b)]++] = (int64_t(F(f, a)) << 32) | int64_t(9 * int64_t(f) + 3 * b + a);
    std::vector<int> unique(n + 1, 0);  // unique[col + 1]: distinct rows in the column
#pragma omp parallel for schedule(static) if (n >= kParallelMinFaces / 2)
    for (int col = 0; col < n; ++col) {
        std::sort(key.begin() + start[col], key.begin() + start[col + 1]);
        for (int k = start[col]; k < start[col + 1]; ++k)
            unique[col + 1] += k == start[col] || (key[k] >> 32) != (key[k - 1] >> 32);
    }
    for (int col = 0; col < n; ++col) unique[col + 1] += unique[col];
    pattern_.resizeNonZeros(unique[n]);
    std::copy(unique.begin(), unique.end(), pattern_.outerIndexPtr());
    int* inner = pattern_.innerIndexPtr();
    source_start_.resize(unique[n] + 1);
    source_.resize(key.size());
    source_start_[unique[n]] = static_cast<int>(key.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinFaces / 2)
    for (int col = 0; col < n; ++col) {
        int pos = unique[col] - 1;
        for (int k = start[col]; k < start[col + 1]; ++k) {
            const int row = int(key[k] >> 32);
            if (k == start[col] || row != inner[pos]) {
                inner[++pos] = row;
                source_start_[pos] = k;
            }
            source_[k] = int(key[k] & 0xffffffffLL);
        }
    }
}

SparseMatrix AssemblyPattern::assemble(const std::vector<Eigen::Matrix3d>& K) const {
    if (int(K.size()) != faces_)
        throw InvalidInputError("AssemblyPattern::assemble: " + std::to_string(K.size()) + " blocks for " +
                                    std::to_string(faces_) + " faces");
    SparseMatrix L = pattern_;
    // Matrix3d is column-major, so K[f](a, b) is element 3 b + a of its 9 and the block entry
    // e = 9 f + 3 b + a indexes the blocks' storage directly.
    static_assert(sizeof(Eigen::Matrix3d) == 9 * sizeof(double), "blocks must be contiguous");
    const double* blocks = K.empty() ? nullptr : K[0].data();
    double* value = L.valuePtr();
    const int nnz = static_cast<int>(L.nonZeros());
#pragma omp parallel for schedule(static) if (nnz >= 4 * kParallelMinFaces)
    for (int k = 0; k < nnz; ++k) {
        double sum = 0.0;
        for (int s = source_start_[k]; s < source_start_[k + 1]; ++s) sum += blocks[source_[s]];
        value[k] = sum;
    }
    return L;
}

SparseMatrix assemble(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K) {
    return AssemblyPattern(F, num_vertices).assemble(K);
}

std::vector<Eigen::Matrix3d> cot_stiffness_blocks(const Mesh& mesh) {
    std::vector<Eigen::Matrix3d> K(mesh.num_faces());
#pragma omp parallel for schedule(static) if (mesh.num_faces() >= kParallelMinFaces)
    for (int f = 0; f < mesh.num_faces(); ++f)
        K[f] = cot_stiffness(mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)));
    return K;
}

SparseMatrix cotan_laplacian(const Mesh& mesh) {
    return assemble(mesh.F, mesh.num_vertices(), cot_stiffness_blocks(mesh));
}

RowMatrix2d apply_blocks(const RowMatrix3i& F, int num_vertices, const std::vector<Eigen::Matrix3d>& K,
                         const std::vector<Matrix32d>& corners) {
    RowMatrix2d b = RowMatrix2d::Zero(num_vertices, 2);
    for (int f = 0; f < F.rows(); ++f) {
        const Matrix32d local = K[f] * corners[f];
        for (int a = 0; a < 3; ++a) b.row(F(f, a)) += local.row(a);
    }
    return b;
}

SparseMatrix mean_value_laplacian(const Mesh& mesh) {
    // w_ij = (tan(alpha/2) + tan(beta/2)) / |x_i - x_j|, alpha and beta the angles at i of the
    // two triangles beside edge ij; each triangle contributes its half at corner i.
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(12 * mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) {
        for (int a = 0; a < 3; ++a) {
            const int i = mesh.F(f, a), j = mesh.F(f, (a + 1) % 3), k = mesh.F(f, (a + 2) % 3);
            const Eigen::Vector3d dj = (mesh.V.row(j) - mesh.V.row(i)).transpose();
            const Eigen::Vector3d dk = (mesh.V.row(k) - mesh.V.row(i)).transpose();
            const double angle = std::atan2(dj.cross(dk).norm(), dj.dot(dk));
            const double t = std::tan(angle / 2.0);
            for (const auto& [n, d] : {std::pair<int, double>{j, dj.norm()}, {k, dk.norm()}}) {
                triplets.emplace_back(i, n, -t / d);
                triplets.emplace_back(i, i, t / d);
            }
        }
    }
    SparseMatrix W(mesh.num_vertices(), mesh.num_vertices());
    W.setFromTriplets(triplets.begin(), triplets.end());
    W.makeCompressed();
    return W;
}

}  // namespace bfree
