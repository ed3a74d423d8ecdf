#include "core/solve/linear_solve.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>

#include "core/error.h"

namespace bfree {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

using Cholmod = Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>;

struct Pattern {
    std::vector<int> outer, inner;
    explicit Pattern(const SparseMatrix& A)
        : outer(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1),
          inner(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros()) {}
    bool operator==(const Pattern& o) const { return outer == o.outer && inner == o.inner; }
};

void check_solution(const SparseMatrix& A, const Eigen::MatrixXd& X, const Eigen::MatrixXd& B,
                    const std::string& stage, SolveInfo& info) {
    if (!X.allFinite()) throw SolverError(stage + ": solve produced non-finite values");
    const double rhs = B.norm();
    info.residual = (A * X - B).norm() / (rhs > 0.0 ? rhs : 1.0);
    if (!(info.residual <= 1e-8))
        throw SolverError(stage + ": relative residual " + std::to_string(info.residual) +
                          " exceeds 1e-8 (ill-conditioned system)");
}

}  // namespace

struct SolverCache::Impl {
    struct Entry {
        Pattern pattern;
        std::unique_ptr<Cholmod> solver;
    };
    std::vector<Entry> entries;
    int analyses = 0, factorizations = 0;
};

SolverCache::SolverCache() : impl_(std::make_unique<Impl>()) {}
SolverCache::~SolverCache() = default;
int SolverCache::analyses() const { return impl_->analyses; }
int SolverCache::factorizations() const { return impl_->factorizations; }

RowMatrix2d SolverCache::factor_and_solve(const SparseMatrix& A, const RowMatrix2d& B,
                                          const std::string& stage, SolveInfo& info) {
    Pattern pattern(A);
    Cholmod* solver = nullptr;
    for (auto& e : impl_->entries)
        if (e.pattern == pattern) solver = e.solver.get();
    info.reused_analysis = solver != nullptr;
    if (!solver) {
        auto t0 = Clock::now();
        impl_->entries.push_back({std::move(pattern), std::make_unique<Cholmod>()});
        solver = impl_->entries.back().solver.get();
        solver->cholmod().print = 0;  // failures are reported as SolverError, not printed
        solver->analyzePattern(A);
        ++impl_->analyses;
        info.analyze_seconds = seconds_since(t0);
    }
    auto t1 = Clock::now();
    solver->factorize(A);
    ++impl_->factorizations;
    info.factor_seconds = seconds_since(t1);
    if (solver->info() != Eigen::Success)
        throw SolverError(stage + ": CHOLMOD factorization failed (matrix not positive definite)");
    auto t2 = Clock::now();
    Eigen::MatrixXd X = solver->solve(Eigen::MatrixXd(B));
    info.solve_seconds = seconds_since(t2);
    info.method = "cholmod-supernodal";
    check_solution(A, X, B, stage, info);
    return X;
}

namespace {

// Index of each vertex among the free ones (-1 for fixed).
std::vector<int> free_index(int n, const std::vector<int>& fixed, const std::string& stage) {
    std::vector<int> index(n, 0);
    for (int v : fixed) {
        if (v < 0 || v >= n) throw InvalidInputError(stage + ": fixed vertex " + std::to_string(v) + " out of range");
        index[v] = -1;
    }
    int count = 0;
    for (int& i : index)
        if (i == 0) i = count++;
    return index;
}

RowMatrix2d solve_umfpack(const SparseMatrix& A, const RowMatrix2d& B, const std::string& stage, SolveInfo& info) {
    Eigen::UmfPackLU<SparseMatrix> lu;
    auto t0 = Clock::now();
    lu.analyzePattern(A);
    info.analyze_seconds = seconds_since(t0);
    auto t1 = Clock::now();
    lu.factorize(A);
    info.factor_seconds = seconds_since(t1);
    if (lu.info() != Eigen::Success) throw SolverError(stage + ": UMFPACK factorization failed (singular matrix)");
    auto t2 = Clock::now();
    Eigen::MatrixXd X = lu.solve(Eigen::MatrixXd(B));
    info.solve_seconds = seconds_since(t2);
    info.method = "umfpack";
    check_solution(A, X, B, stage, info);
    return X;
}

}  // namespace

RowMatrix2d solve_with_fixed(const SparseMatrix& A, const std::vector<int>& fixed,
                             const RowMatrix2d& X_fixed, const RowMatrix2d& rhs, bool symmetric,
                             SolverCache* cache, const std::string& stage, SolveInfo& info) {
    const int n = static_cast<int>(A.rows());
    const std::vector<int> index = free_index(n, fixed, stage);
    RowMatrix2d X(n, 2);
    for (size_t k = 0; k < fixed.size(); ++k) X.row(fixed[k]) = X_fixed.row(k);
    const int nfree = n - static_cast<int>(fixed.size());
    info.unknowns = nfree;
    if (nfree == 0) {
        info.method = "none";
        return X;
    }
    // B_F = rhs_F - A_FB X_B, A_FF gathered column by column.
    RowMatrix2d B = RowMatrix2d::Zero(nfree, 2);
    if (rhs.rows() == n)
        for (int v = 0; v < n; ++v)
            if (index[v] >= 0) B.row(index[v]) = rhs.row(v);
    // The free indices keep the original order, so filtering A column by column yields sorted
    // columns that can be appended directly.
    SparseMatrix Aff(nfree, nfree);
    Aff.reserve(A.nonZeros());
    for (int col = 0; col < n; ++col) {
        if (index[col] >= 0) Aff.startVec(index[col]);
        for (SparseMatrix::InnerIterator it(A, col); it; ++it) {
            const int row = static_cast<int>(it.row());
            if (index[row] < 0) continue;
            if (index[col] >= 0)
                Aff.insertBack(index[row], index[col]) = it.value();
            else
                B.row(index[row]) -= it.value() * X.row(col);
        }
    }
    Aff.finalize();
    Aff.makeCompressed();
    if (!B.allFinite()) throw SolverError(stage + ": right-hand side is not finite");
    RowMatrix2d Xf;
    if (!symmetric) {
        Xf = solve_umfpack(Aff, B, stage, info);
    } else if (cache) {
        Xf = cache->factor_and_solve(Aff, B, stage, info);
    } else {
        SolverCache local;
        Xf = local.factor_and_solve(Aff, B, stage, info);
    }
    for (int v = 0; v < n; ++v)
        if (index[v] >= 0) X.row(v) = Xf.row(index[v]);
    return X;
}

}  // namespace bfree
