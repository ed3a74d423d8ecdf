#include "core/repair/embedding.h"

#include <Eigen/SparseCholesky>
#include <Eigen/UmfPackSupport>

#include <cmath>
#include <utility>

#include "core/solve/blas.h"

namespace bfree {
namespace {

// The linear system of a convex-combination embedding: a row per movable vertex, the fixed
// neighbours moved to the right-hand side.
class Combinations {
  public:
    explicit Combinations(const std::vector<char>& movable) : slot_(movable.size(), -1) {
        for (size_t v = 0; v < movable.size(); ++v)
            if (movable[v]) slot_[v] = size_++;
        rhs_ = RowMatrix2d::Zero(size_, 2);
    }
    int size() const { return size_; }
    bool movable(int v) const { return slot_[size_t(v)] >= 0; }

    // Weight w of neighbour j in the combination of movable vertex i.
    void add(int i, int j, double w, const RowMatrix2d& X) {
        triplets_.emplace_back(slot_[i], slot_[i], w);
        if (slot_[j] >= 0) triplets_.emplace_back(slot_[i], slot_[j], -w);
        else rhs_.row(slot_[i]) += w * X.row(j);
    }

    // Solves with `Solver` (an Eigen sparse solver) and writes the movable rows of X.
    template <class Solver>
    bool solve(RowMatrix2d& X) const {
        Eigen::SparseMatrix<double> L(size_, size_);
        L.setFromTriplets(triplets_.begin(), triplets_.end());
        Solver solver(L);
        if (solver.info() != Eigen::Success) return false;
        const RowMatrix2d Y = solver.solve(Eigen::MatrixXd(rhs_));
        if (!Y.allFinite()) return false;
        for (size_t v = 0; v < slot_.size(); ++v)
            if (slot_[v] >= 0) X.row(Eigen::Index(v)) = Y.row(slot_[v]);
        return true;
    }

  private:
    std::vector<int> slot_;  // #X: row of the system, -1 when fixed
    int size_ = 0;
    std::vector<Eigen::Triplet<double>> triplets_;
    RowMatrix2d rhs_;
};

}  // namespace

bool tutte_embedding(const RowMatrix3i& F, const std::vector<char>& movable, RowMatrix2d& X) {
    Combinations c(movable);
    if (c.size() == 0) return true;
    for (int t = 0; t < F.rows(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int i = F(t, k), j = F(t, (k + 1) % 3);  // each edge once per incident face
            for (const auto& [a, b] : {std::pair{i, j}, std::pair{j, i}})
                if (c.movable(a)) c.add(a, b, 1.0, X);
        }
    return c.solve<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(X);
}

bool mean_value_embedding(const UntangleProblem& p, const std::vector<char>& movable, RowMatrix2d& X) {
    Combinations c(movable);
    if (c.size() == 0) return true;
    for (int t = 0; t < p.F.rows(); ++t) {
        const Eigen::Matrix2d E = p.ref_inverse[t].inverse();  // reference edges r1 - r0, r2 - r0
        const Eigen::Vector2d r[3] = {Eigen::Vector2d::Zero(), E.col(0), E.col(1)};
        for (int k = 0; k < 3; ++k) {
            const int i = p.F(t, k);
            if (!c.movable(i)) continue;
            const Eigen::Vector2d a = r[(k + 1) % 3] - r[k], b = r[(k + 2) % 3] - r[k];
            const double half_tan = std::tan(0.5 * std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)));
            c.add(i, p.F(t, (k + 1) % 3), half_tan / a.norm(), X);
            c.add(i, p.F(t, (k + 2) % 3), half_tan / b.norm(), X);
        }
    }
    configure_blas();
    return c.solve<Eigen::UmfPackLU<Eigen::SparseMatrix<double>>>(X);
}

}  // namespace bfree
