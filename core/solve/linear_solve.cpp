#include "core/solve/linear_solve.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>

#include "core/error.h"
#include "core/solve/cholmod_settings.h"
#include "core/solve/split_cholesky.h"
#include "core/solve/supernodal_solve.h"
#include "core/timing.h"

namespace bfree {
namespace {

using Clock = std::chrono::steady_clock;

struct Pattern {
    std::vector<int> outer, inner;
    explicit Pattern(const SparseMatrix& A)
        : outer(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1),
          inner(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros()) {}
    // Compared in place: a copy of A's pattern is 17 MB at 1.25M faces.
    bool matches(const SparseMatrix& A) const {
        return outer.size() == size_t(A.outerSize() + 1) && inner.size() == size_t(A.nonZeros()) &&
               std::equal(outer.begin(), outer.end(), A.outerIndexPtr()) &&
               std::equal(inner.begin(), inner.end(), A.innerIndexPtr());
    }
};

using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// Whether `values` (those of a kept or coming factor; empty: none) are A's, entry for entry.
bool same_values(const std::vector<double>& values, const SparseMatrix& A) {
    return !values.empty() && values.size() == size_t(A.nonZeros()) &&
           std::equal(values.begin(), values.end(), A.valuePtr());
}

void check_solution(const SparseMatrix& A, const Eigen::MatrixXd& X, const Eigen::MatrixXd& B,
                    const std::string& stage, SolveInfo& info) {
    if (!X.allFinite()) throw SolverError(stage + ": solve produced non-finite values");
    const double rhs = B.norm();
    info.residual = (A * X - B).norm() / (rhs > 0.0 ? rhs : 1.0);
    if (!(info.residual <= 1e-8)) {
        char text[32];  // %g: std::to_string's %f printed 3e-7 as 0.000000
        std::snprintf(text, sizeof text, "%.3g", info.residual);
        throw SolverError(stage + ": relative residual " + text + " exceeds 1e-8 (ill-conditioned system)");
    }
}

// Elimination tree of symmetric A (Liu's algorithm with path compression): parent per column.
std::vector<int> elimination_tree(const SparseMatrix& A) {
    const int n = static_cast<int>(A.cols());
    std::vector<int> parent(n, -1), ancestor(n, -1);
    for (int k = 0; k < n; ++k)
        for (SparseMatrix::InnerIterator it(A, k); it; ++it) {
            for (int i = static_cast<int>(it.row()); i != -1 && i < k;) {
                const int next = ancestor[i];
                ancestor[i] = k;
                if (next == -1) {
                    parent[i] = k;
                    break;
                }
                i = next;
            }
        }
    return parent;
}

// Leading rows first (AMD within them), the rest after (AMD within them), then each part
// postordered in the elimination tree so that supernodes are contiguous. A postorder within
// the parts is still a topological order of the tree (parents follow children, and every
// leading column precedes every trailing one), so fill is unchanged.
Permutation leading_first_ordering(const SparseMatrix& A, const std::vector<char>& leading) {
    const int n = static_cast<int>(A.rows());
    std::vector<int> sets[2];
    for (int i = 0; i < n; ++i) sets[leading[i] ? 0 : 1].push_back(i);
    std::vector<int> order;  // order[new] = old
    order.reserve(n);
    for (const std::vector<int>& set : sets) {
        std::vector<int> local(n, -1);
        for (int k = 0; k < int(set.size()); ++k) local[set[k]] = k;
        SparseMatrix block(set.size(), set.size());
        std::vector<Eigen::Triplet<double>> t;
        for (int col : set)
            for (SparseMatrix::InnerIterator it(A, col); it; ++it)
                if (local[it.row()] >= 0) t.emplace_back(local[it.row()], local[col], it.value());
        block.setFromTriplets(t.begin(), t.end());
        Eigen::AMDOrdering<int> amd;
        Permutation local_order;  // indices()[new] = old
        amd(block, local_order);
        for (int k = 0; k < int(set.size()); ++k) order.push_back(set[local_order.indices()[k]]);
    }
    // Postorder the elimination tree of the permuted matrix, leading part first.
    Permutation P(n);
    for (int k = 0; k < n; ++k) P.indices()[order[k]] = k;
    SparseMatrix Ap;
    Ap = A.twistedBy(P);
    const std::vector<int> parent = elimination_tree(Ap);
    const int m = static_cast<int>(sets[0].size());
    std::vector<std::vector<int>> children(n);
    for (int k = n - 1; k >= 0; --k)
        if (parent[k] >= 0) children[parent[k]].push_back(k);
    std::vector<int> post;
    post.reserve(n);
    std::vector<std::pair<int, size_t>> stack;
    auto visit = [&](int root, bool leading_part) {
        stack.push_back({root, 0});
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            if (next < children[node].size()) {
                const int child = children[node][next++];
                if ((child < m) == leading_part) stack.push_back({child, 0});
            } else {
                post.push_back(node);
                stack.pop_back();
            }
        }
    };
    for (int k = 0; k < m; ++k)  // roots of the leading forest
        if (parent[k] < 0 || parent[k] >= m) visit(k, true);
    for (int k = m; k < n; ++k)  // roots of the trailing forest
        if (parent[k] < 0) visit(k, false);
    Permutation Q(n);  // final: old -> new
    for (int k = 0; k < n; ++k) Q.indices()[order[post[k]]] = k;
    return Q;
}

}  // namespace

struct SolverCache::Impl {
    struct Entry {
        Pattern pattern;            // of A as given
        Permutation perm;           // size 0: CHOLMOD orders; else P A P^T is factored in natural order
        std::vector<char> leading;  // the rows perm puts first (leading_block_solve); else empty
        std::vector<double> values; // A's values at the last numeric factorization
        std::unique_ptr<Cholmod> solver;       // one core, CHOLMOD (null when split)
        std::unique_ptr<SplitCholesky> split;  // both cores (null when not)
        std::future<void> pending;  // a factorization started by prefactor(), not yet joined
        SolveInfo pending_info;     // its timings
        std::vector<double> pending_values;  // the values it factors
    };
    // Entries stay at one address: a prefactor() thread works on its own entry meanwhile.
    std::vector<std::unique_ptr<Entry>> entries;
    SolverOptions options;
    int analyses = 0, factorizations = 0;
    // Per mesh vertex, its part in the separator of the last split matrix whose rows were named
    // by vertex (kUnassigned where unknown): the other systems of the same mesh reuse it.
    std::vector<signed char> vertex_part;

    ~Impl() {
        for (auto& e : entries)
            if (e->pending.valid()) e->pending.wait();
    }

    // An entry of A's pattern: one holding or computing A's own factor, else one no thread is
    // busy with, else any (prefactor() may have started a second factorization of a pattern).
    Entry* find(const SparseMatrix& A) {
        Entry *idle = nullptr, *any = nullptr;
        for (auto& e : entries) {
            if (!e->pattern.matches(A)) continue;
            if (same_values(e->pending.valid() ? e->pending_values : e->values, A)) return e.get();
            if (!idle && !e->pending.valid()) idle = e.get();
            if (!any) any = e.get();
        }
        return idle ? idle : any;
    }

    // `copied_analysis`: the entry will adopt another's analysis instead of making its own.
    Entry& add(const SparseMatrix& A, Permutation perm, bool copied_analysis = false, std::vector<char> leading = {}) {
        entries.push_back(std::make_unique<Entry>(
            Entry{Pattern(A), std::move(perm), std::move(leading), {},
                  std::make_unique<Cholmod>(), nullptr, {}, {}, {}}));
        Entry& e = *entries.back();
        if (!copied_analysis) ++analyses;
        configure(e.solver->cholmod(), options.merge_supernodes);
        if (e.perm.size() > 0) {
            // Keep the given order: no fill-reducing ordering, no etree postordering.
            e.solver->cholmod().nmethods = 1;
            e.solver->cholmod().method[0].ordering = CHOLMOD_NATURAL;
            e.solver->cholmod().postorder = 0;
        }
        return e;
    }

    // A itself, or P A P^T in `storage` when the entry keeps its own order (no copy of A).
    static const SparseMatrix& arranged(const Entry& e, const SparseMatrix& A, SparseMatrix& storage) {
        if (e.perm.size() == 0) return A;
        storage = A.twistedBy(e.perm);
        return storage;
    }

    // Touches only `e`, so it may run on another thread.
    static void analyze(Entry& e, const SparseMatrix& A, SolveInfo& info) {
        const SerialOpenMP serial;
        const auto t0 = Clock::now();
        SparseMatrix storage;
        e.solver->analyzePattern(arranged(e, A, storage));
        info.analyze_seconds = seconds_since(t0);
    }

    // A split analysis of A (both cores) when a good separator exists: from `row_vertex` (the
    // mesh vertex of each row, may be empty) and a separator found for another system of the
    // same mesh, else by bisecting A. Else the plain one.
    void analyze_large(Entry& e, const SparseMatrix& A, const std::vector<int>& row_vertex, SolveInfo& info) {
        const auto t0 = Clock::now();
        const std::vector<signed char> part = separator_for(A, row_vertex);
        if (part.empty()) {
            analyze(e, A, info);
        } else {
            e.solver.reset();
            e.split = std::make_unique<SplitCholesky>(A, part, options.merge_supernodes);
        }
        info.analyze_seconds = seconds_since(t0);
    }

    std::vector<signed char> separator_for(const SparseMatrix& A, const std::vector<int>& row_vertex) {
        const int n = static_cast<int>(A.rows());
        std::vector<signed char> part;
        if (!row_vertex.empty() && !vertex_part.empty()) {
            part.assign(n, kUnassigned);
            int known = 0;
            for (int i = 0; i < n; ++i)
                if (size_t(row_vertex[i]) < vertex_part.size() && vertex_part[row_vertex[i]] != kUnassigned) {
                    part[i] = vertex_part[row_vertex[i]];
                    ++known;
                }
            // Mostly the same rows (stage 0's interior, stage 1's all but one vertex): complete it.
            part = known >= 0.9 * n ? complete_separator(A, std::move(part)) : std::vector<signed char>();
            if (!part.empty() && !separates(A, part)) part.clear();
        }
        if (part.empty()) part = vertex_separator(A);
        if (part.empty() || !worth_splitting(part)) return {};
        if (!row_vertex.empty()) {
            const int top = *std::max_element(row_vertex.begin(), row_vertex.end());
            if (int(vertex_part.size()) <= top) vertex_part.resize(top + 1, kUnassigned);
            for (int i = 0; i < n; ++i) vertex_part[row_vertex[i]] = part[i];
        }
        return part;
    }

    // Numeric factorization; false when A is not positive definite. Touches only `e`.
    static bool factor_numeric(Entry& e, const SparseMatrix& A, SolveInfo& info) {
        const SerialOpenMP serial;
        const auto t0 = Clock::now();
        e.values.clear();
        if (e.split) {
            const bool ok = e.split->factorize(A);
            info.factor_seconds = seconds_since(t0);
            if (!ok) return false;
        } else {
            SparseMatrix storage;
            e.solver->factorize(arranged(e, A, storage));
            info.factor_seconds = seconds_since(t0);
            if (e.solver->info() != Eigen::Success) return false;
        }
        e.values.assign(A.valuePtr(), A.valuePtr() + A.nonZeros());
        return true;
    }

    // Waits for a prefactor() of `e` and takes over its timings (they were spent meanwhile).
    void join(Entry& e, SolveInfo& info) {
        if (!e.pending.valid()) return;
        const auto t0 = Clock::now();
        e.pending.get();
        std::vector<double>().swap(e.pending_values);
        info.waited_seconds = seconds_since(t0);
        info.analyze_seconds = e.pending_info.analyze_seconds;
        info.factor_seconds = e.pending_info.factor_seconds;
        info.factored_ahead = true;
    }

    void factorize(Entry& e, const SparseMatrix& A, const std::string& stage, SolveInfo& info) {
        join(e, info);
        info.reused_factor = same_values(e.values, A);
        keep_only_numeric(&e);
        if (info.reused_factor) return;
        ++factorizations;
        if (!factor_numeric(e, A, info))
            throw SolverError(stage + ": Cholesky factorization failed (matrix not positive definite)");
    }

    // One numeric factor is kept, besides one that prefactor() is computing: at 1.25M faces each
    // holds 490 MB, and keeping stage 0's through stages 1 and 2 put the peak at 1.94 GB. The
    // others fall back to their symbolic analysis, which the next factorization of their
    // pattern (stage 3 for stage 0's) reuses.
    void keep_only_numeric(const Entry* keep) {
        for (auto& e : entries) {
            if (e.get() == keep || e->pending.valid() || e->values.empty()) continue;
            std::vector<double>().swap(e->values);  // frees them: no numeric factor to match
            if (e->split) {
                e->split->drop_numeric();
                continue;
            }
            cholmod_factor* L = e->solver->factor();
            cholmod_change_factor(CHOLMOD_PATTERN, L->is_ll, L->is_super, 1, 1, L, &e->solver->cholmod());
        }
    }
};

SolverCache::SolverCache(SolverOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->options = options;
}
SolverCache::~SolverCache() = default;
int SolverCache::analyses() const { return impl_->analyses; }
void SolverCache::release_factors() { impl_->keep_only_numeric(nullptr); }
int SolverCache::factorizations() const { return impl_->factorizations; }

bool SolverCache::splits(int rows) const { return rows >= impl_->options.split_min_rows; }

double SolverCache::analyze(const SparseMatrix& A) {
    if (impl_->find(A)) return 0.0;
    Impl::Entry& e = impl_->add(A, Permutation());
    SolveInfo info;
    Impl::analyze(e, A, info);
    return info.analyze_seconds;
}

void SolverCache::prefactor(const SparseMatrix& A) {
    if (splits(static_cast<int>(A.rows()))) return;
    Impl::Entry* known = impl_->find(A);
    const bool analysed = known && !known->pending.valid() && known->solver && known->perm.size() == 0;
    if (known && !analysed) return;  // being factored already, or not to be shared
    if (known && same_values(known->values, A)) return;  // factored already
    Impl::Entry& e = impl_->add(A, Permutation(), analysed);
    if (analysed && !e.solver->adopt_analysis(*known->solver)) throw std::bad_alloc();
    ++impl_->factorizations;
    // A copy: the caller's matrix may be gone when the thread runs. A failure here is left for
    // factor_and_solve, which refactors and reports it with the stage's name.
    e.pending_values.assign(A.valuePtr(), A.valuePtr() + A.nonZeros());
    e.pending = std::async(std::launch::async, [&e, A, analysed] {
        if (!analysed) Impl::analyze(e, A, e.pending_info);
        Impl::factor_numeric(e, A, e.pending_info);
    });
}

RowMatrix2d SolverCache::factor_and_solve(const SparseMatrix& A, const RowMatrix2d& B, const std::string& stage,
                                          SolveInfo& info, const std::vector<int>& row_vertex) {
    Impl::Entry* e = impl_->find(A);
    info.reused_analysis = e != nullptr && !e->pending.valid();
    if (!e) {
        e = &impl_->add(A, Permutation());
        if (splits(static_cast<int>(A.rows())))
            impl_->analyze_large(*e, A, row_vertex, info);
        else
            Impl::analyze(*e, A, info);
    }
    impl_->factorize(*e, A, stage, info);
    const SerialOpenMP serial;
    const auto t0 = Clock::now();
    Eigen::MatrixXd X;
    if (e->split) {
        X = e->split->solve(Eigen::MatrixXd(B));
    } else if (e->perm.size() == 0) {
        X = supernodal_solve(*e->solver->factor(), B);
    } else {
        const Eigen::MatrixXd Bp = e->perm * Eigen::MatrixXd(B);
        X = e->perm.inverse() * supernodal_solve(*e->solver->factor(), Bp);
    }
    info.solve_seconds = seconds_since(t0);
    info.method = e->split       ? "cholmod-supernodal, split on 2 cores (separator of " +
                                 std::to_string(e->split->separator_size()) + " rows)"
                                  : "cholmod-supernodal";
    check_solution(A, X, B, stage, info);
    return X;
}

RowMatrix2d SolverCache::leading_block_solve(const SparseMatrix& A, const std::vector<char>& leading,
                                             const RowMatrix2d& B, const std::string& stage, SolveInfo& info) {
    Impl::Entry* e = impl_->find(A);
    // Its ordering puts these rows first: another leading set would drop the wrong rows.
    info.reused_analysis = e != nullptr && e->leading == leading;
    if (!info.reused_analysis) {
        const auto t0 = Clock::now();
        Permutation order = leading_first_ordering(A, leading);
        const double ordering = seconds_since(t0);
        e = &impl_->add(A, std::move(order), false, leading);
        Impl::analyze(*e, A, info);
        info.analyze_seconds += ordering;  // the constrained ordering is part of the analysis
    }
    impl_->factorize(*e, A, stage, info);
    const SerialOpenMP serial;
    const auto t0 = Clock::now();
    // Rows of the leading block are 0..m-1 after the permutation; pad with zeros, forward
    // substitute, drop the trailing part, back substitute.
    const int n = static_cast<int>(A.rows());
    int m = 0;
    for (char c : leading) m += c != 0;
    RowMajorMatrix y = RowMajorMatrix::Zero(n, 2);
    for (int i = 0, k = 0; i < n; ++i)
        if (leading[i]) y.row(e->perm.indices()[i]) = B.row(k++);
    supernodal_forward(*e->solver->factor(), y);
    y.bottomRows(n - m).setZero();
    supernodal_backward(*e->solver->factor(), y);
    RowMatrix2d X(m, 2);
    for (int i = 0, k = 0; i < n; ++i)
        if (leading[i]) X.row(k++) = y.row(e->perm.indices()[i]);
    info.solve_seconds = seconds_since(t0);
    info.method = "cholmod-supernodal (leading block)";
    if (!X.allFinite()) throw SolverError(stage + ": solve produced non-finite values");
    return X;
}

namespace {

// Index of each vertex among the free ones (-1 for fixed).
std::vector<int> free_index(int n, const std::vector<int>& fixed, const std::string& stage) {
    std::vector<int> index(n, 0);
    for (int v : fixed) {
        if (v < 0 || v >= n) throw InvalidInputError(stage + ": fixed vertex " + std::to_string(v) + " out of range");
        // Twice would leave fewer free rows than the reduced system is sized for.
        if (index[v] == -1) throw InvalidInputError(stage + ": fixed vertex " + std::to_string(v) + " given twice");
        index[v] = -1;
    }
    int count = 0;
    for (int& i : index)
        if (i == 0) i = count++;
    return index;
}

RowMatrix2d solve_umfpack(const SparseMatrix& A, const RowMatrix2d& B, const std::string& stage, SolveInfo& info) {
    configure_blas();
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

namespace {

// A_FF and B_F = rhs_F - A_FB X_B for the free rows F, plus X with the fixed rows set.
struct Reduced {
    std::vector<int> index;  // per vertex: its free index, -1 when fixed
    SparseMatrix A;          // #F by #F
    RowMatrix2d B;           // #F by 2
    RowMatrix2d X;           // #V by 2, fixed rows filled
};

// With `dropped` (a subset of `fixed`), only those rows leave the system; the other fixed rows
// stay as padding: their diagonal (1 where not positive, so the matrix stays positive definite)
// and explicit zeros, right-hand side 0. Then `index` numbers the rows kept.
Reduced reduce(const SparseMatrix& A, const std::vector<int>& fixed, const RowMatrix2d& X_fixed,
               const RowMatrix2d& rhs, const std::string& stage, const std::vector<int>* dropped = nullptr) {
    const int n = static_cast<int>(A.rows());
    Reduced r;
    r.index = free_index(n, dropped ? *dropped : fixed, stage);
    const std::vector<int> is_free = dropped ? free_index(n, fixed, stage) : r.index;  // -1 where fixed
    r.X = RowMatrix2d::Zero(n, 2);
    for (size_t k = 0; k < fixed.size(); ++k) r.X.row(fixed[k]) = X_fixed.row(k);
    const int rows = n - static_cast<int>((dropped ? *dropped : fixed).size());
    r.B = RowMatrix2d::Zero(rows, 2);
    if (rhs.rows() == n)
        for (int v = 0; v < n; ++v)
            if (is_free[v] >= 0) r.B.row(r.index[v]) = rhs.row(v);
    // The kept indices keep the original order, so filtering A column by column yields sorted
    // columns that can be appended directly.
    r.A.resize(rows, rows);
    r.A.reserve(A.nonZeros());
    for (int col = 0; col < n; ++col) {
        const bool col_fixed = is_free[col] < 0;
        if (r.index[col] >= 0) r.A.startVec(r.index[col]);
        for (SparseMatrix::InnerIterator it(A, col); it; ++it) {
            const int row = static_cast<int>(it.row());
            if (r.index[row] < 0) continue;
            const bool row_fixed = is_free[row] < 0;
            if (col_fixed && !row_fixed) r.B.row(r.index[row]) -= it.value() * r.X.row(col);
            if (r.index[col] < 0) continue;
            const double diagonal = it.value() > 0.0 ? it.value() : 1.0;
            r.A.insertBack(r.index[row], r.index[col]) =
                !(row_fixed || col_fixed) ? it.value() : row == col ? diagonal : 0.0;
        }
    }
    r.A.finalize();
    r.A.makeCompressed();
    if (!r.B.allFinite()) throw SolverError(stage + ": right-hand side is not finite");
    return r;
}

// The vertex of each free row.
std::vector<int> free_vertices(const std::vector<int>& index) {
    std::vector<int> vertex;
    for (size_t v = 0; v < index.size(); ++v)
        if (index[v] >= 0) vertex.push_back(static_cast<int>(v));
    return vertex;
}

void scatter_free(Reduced& r, const RowMatrix2d& Xf) {
    for (size_t v = 0; v < r.index.size(); ++v)
        if (r.index[v] >= 0) r.X.row(v) = Xf.row(r.index[v]);
}

}  // namespace

RowMatrix2d solve_with_fixed(const SparseMatrix& A, const std::vector<int>& fixed,
                             const RowMatrix2d& X_fixed, const RowMatrix2d& rhs, bool symmetric,
                             SolverCache* cache, const std::string& stage, SolveInfo& info) {
    Reduced r = reduce(A, fixed, X_fixed, rhs, stage);
    info.unknowns = static_cast<int>(r.A.rows());
    if (info.unknowns == 0) {
        info.method = "none";
        return r.X;
    }
    RowMatrix2d Xf;
    if (!symmetric) {
        Xf = solve_umfpack(r.A, r.B, stage, info);
    } else if (cache) {
        Xf = cache->factor_and_solve(r.A, r.B, stage, info, free_vertices(r.index));
    } else {
        SolverCache local;
        Xf = local.factor_and_solve(r.A, r.B, stage, info);
    }
    scatter_free(r, Xf);
    return r.X;
}

RowMatrix2d solve_with_fixed_padded(const SparseMatrix& A, const std::vector<int>& fixed,
                                    const RowMatrix2d& X_fixed, const std::vector<int>& pinned,
                                    SolverCache& cache, const std::string& stage, SolveInfo& info,
                                    bool factor_pinned_ahead) {
    const int n = static_cast<int>(A.rows());
    const std::vector<int> is_fixed = free_index(n, fixed, stage);  // -1 where fixed
    for (int v : pinned)
        if (is_fixed[v] >= 0) throw InvalidInputError(stage + ": pinned vertex " + std::to_string(v) + " is not fixed");
    // Over the rows free of `pinned`; those of the other fixed vertices are padding.
    Reduced r = reduce(A, fixed, X_fixed, RowMatrix2d(), stage, &pinned);
    const int rows = n - static_cast<int>(pinned.size());
    info.unknowns = static_cast<int>(std::count_if(is_fixed.begin(), is_fixed.end(), [](int i) { return i >= 0; }));
    if (info.unknowns == 0) {
        info.method = "none";
        return r.X;
    }
    double analyzed = 0.0;
    bool analyzed_here = false;
    if (factor_pinned_ahead && !cache.splits(rows)) {
        const int before = cache.analyses();
        analyzed = cache.analyze(r.A);
        analyzed_here = cache.analyses() > before;
        cache.prefactor(reduce(A, pinned, RowMatrix2d::Zero(pinned.size(), 2), RowMatrix2d(), stage).A);
    }
    const RowMatrix2d Xf = cache.factor_and_solve(r.A, r.B, stage, info, free_vertices(r.index));
    if (analyzed_here) {  // the solve found the analysis made just above for it
        info.analyze_seconds = analyzed;
        info.reused_analysis = false;
    }
    for (int v = 0; v < n; ++v)
        if (r.index[v] >= 0 && is_fixed[v] >= 0) r.X.row(v) = Xf.row(r.index[v]);
    return r.X;
}

RowMatrix2d solve_with_fixed_shared(const SparseMatrix& A, const std::vector<int>& fixed,
                                    const RowMatrix2d& X_fixed, const std::vector<int>& pinned,
                                    SolverCache& cache, const std::string& stage, SolveInfo& info) {
    Reduced r = reduce(A, fixed, X_fixed, RowMatrix2d(), stage);
    info.unknowns = static_cast<int>(r.A.rows());
    if (info.unknowns == 0) {
        info.method = "none";
        return r.X;
    }
    // The larger system: only `pinned` fixed. Its free vertices in order; F's come first.
    const std::vector<int> larger = free_index(static_cast<int>(A.rows()), pinned, stage);
    const Reduced big = reduce(A, pinned, RowMatrix2d::Zero(pinned.size(), 2), RowMatrix2d(), stage);
    std::vector<char> leading(big.A.rows(), 0);
    for (size_t v = 0; v < larger.size(); ++v)
        if (larger[v] >= 0 && r.index[v] >= 0) leading[larger[v]] = 1;
    const RowMatrix2d Xf = cache.leading_block_solve(big.A, leading, r.B, stage, info);
    check_solution(r.A, Xf, r.B, stage, info);
    scatter_free(r, Xf);
    return r.X;
}

}  // namespace bfree
