#include "core/repair/mean_value_embedding.h"

#include <Eigen/UmfPackSupport>

#include <cmath>
#include <utility>

namespace bfree {

bool mean_value_embedding(const UntangleProblem& p, const std::vector<char>& movable, RowMatrix2d& X) {
    const int n = int(X.rows());
    std::vector<int> slot(n, -1);
    int m = 0;
    for (int v = 0; v < n; ++v)
        if (movable[v]) slot[v] = m++;
    if (m == 0) return true;
    std::vector<Eigen::Triplet<double>> triplets;
    RowMatrix2d rhs = RowMatrix2d::Zero(m, 2);
    for (int t = 0; t < p.F.rows(); ++t) {
        const Eigen::Matrix2d E = p.ref_inverse[t].inverse();  // reference edges r1 - r0, r2 - r0
        const Eigen::Vector2d r[3] = {Eigen::Vector2d::Zero(), E.col(0), E.col(1)};
        for (int c = 0; c < 3; ++c) {
            const int i = p.F(t, c);
            if (slot[i] < 0) continue;
            const Eigen::Vector2d a = r[(c + 1) % 3] - r[c], b = r[(c + 2) % 3] - r[c];
            const double half_tan = std::tan(0.5 * std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)));
            for (const auto& [j, length] : {std::pair{p.F(t, (c + 1) % 3), a.norm()}, std::pair{p.F(t, (c + 2) % 3), b.norm()}}) {
                const double w = half_tan / length;
                triplets.emplace_back(slot[i], slot[i], w);
                if (slot[j] >= 0) triplets.emplace_back(slot[i], slot[j], -w);
                else rhs.row(slot[i]) += w * X.row(j);
            }
        }
    }
    Eigen::SparseMatrix<double> L(m, m);
    L.setFromTriplets(triplets.begin(), triplets.end());
    L.makeCompressed();
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu(L);
    if (lu.info() != Eigen::Success) return false;
    const RowMatrix2d Y = lu.solve(Eigen::MatrixXd(rhs));
    if (!Y.allFinite()) return false;
    for (int v = 0; v < n; ++v)
        if (slot[v] >= 0) X.row(v) = Y.row(slot[v]);
    return true;
}

}  // namespace bfree
