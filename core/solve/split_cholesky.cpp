#include "core/solve/split_cholesky.h"

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "core/solve/cholmod_settings.h"
#include "core/solve/supernodal_solve.h"

namespace bfree {

// One thread for every split factorization's second half: starting one per call cost more
// than a 78K-face solve gains, and one thread keeps reusing its allocator arena's pages
// (fresh pages are expensive on this VM).
class SplitCholesky::Partner {
  public:
    static Partner& shared() {
        static Partner partner;
        return partner;
    }

    // f(0) here and f(1) on the partner thread; both have returned when this does, and an
    // exception from either is rethrown here. While another caller holds the partner, both
    // halves run here, one after the other.
    void on_both_cores(const std::function<void(int)>& f) {
        std::unique_lock<std::mutex> busy(busy_, std::try_to_lock);
        if (!busy.owns_lock()) {
            const SerialOpenMP serial;
            f(0);
            f(1);
            return;
        }
        run(f);
    }

  private:
    Partner() : thread_([this] { loop(); }) {}
    ~Partner() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            quit_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }

    void run(const std::function<void(int)>& f) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            job_ = &f;
            error_ = nullptr;
        }
        wake_.notify_one();
        std::exception_ptr mine;
        try {
            const SerialOpenMP serial;
            f(0);
        } catch (...) {
            mine = std::current_exception();
        }
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return job_ == nullptr; });
        if (mine) std::rethrow_exception(mine);
        if (error_) std::rethrow_exception(error_);
    }

    void loop() {
        const SerialOpenMP serial;
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return quit_ || job_ != nullptr; });
            if (quit_) return;
            lock.unlock();
            std::exception_ptr error;
            try {
                (*job_)(1);
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            error_ = error;
            job_ = nullptr;
            done_.notify_one();
        }
    }

    std::mutex busy_;  // held by the caller of on_both_cores()
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(int)>* job_ = nullptr;
    std::exception_ptr error_;
    bool quit_ = false;
    std::thread thread_;  // last: starts after the members it uses
};

std::vector<signed char> vertex_separator(const SparseMatrix& A) {
    const int n = static_cast<int>(A.rows());
    if (n < 3) return {};
    cholmod_common c;
    cholmod_start(&c);
    c.print = 0;
    cholmod_sparse view = Eigen::viewAsCholmod(A);
    view.stype = -1;  // symmetric: the lower triangle is read
    std::vector<int> partition(n);
    const SuiteSparse_long size = cholmod_bisect(&view, nullptr, 0, 1, partition.data(), &c);
    const bool ok = size >= 0 && c.status == CHOLMOD_OK;
    cholmod_finish(&c);
    if (!ok) return {};
    return std::vector<signed char>(partition.begin(), partition.end());
}

std::vector<signed char> complete_separator(const SparseMatrix& A, std::vector<signed char> part) {
    for (int j = 0; j < A.cols(); ++j) {
        if (part[j] != kUnassigned) continue;
        bool side[2] = {false, false};
        for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
            const signed char p = part[it.row()];
            if (p == kHalf0 || p == kHalf1) side[p] = true;
        }
        part[j] = side[0] && side[1] ? kSeparator : side[1] ? kHalf1 : kHalf0;
    }
    return part;
}

bool separates(const SparseMatrix& A, const std::vector<signed char>& part) {
    for (int j = 0; j < A.cols(); ++j)
        for (SparseMatrix::InnerIterator it(A, j); it; ++it)
            if ((part[j] == kHalf0 && part[it.row()] == kHalf1) || (part[j] == kHalf1 && part[it.row()] == kHalf0))
                return false;
    return true;
}

bool worth_splitting(const std::vector<signed char>& part) {
    const long n = static_cast<long>(part.size());
    const long n0 = std::count(part.begin(), part.end(), kHalf0), n1 = std::count(part.begin(), part.end(), kHalf1);
    const long ns = n - n0 - n1;
    // The dense part (two rank updates and a Cholesky of #S by #S, plus each half's dense
    // trailing block) costs about 3 #S^3 flops: measured 6 ms at #S = 200, 42 ms at 500 and
    // 0.21 s at 1000. A mesh's separators grow like sqrt(#rows) (the cut camel's: 49 of 40K,
    // 197 of 628K), and at #S = sqrt(#rows) the dense part stays well below what the halves save.
    return n0 >= n / 5 && n1 >= n / 5 && ns * ns <= n && ns <= n / 8;
}

struct SplitCholesky::Half {
    std::vector<int> rows;      // local index -> row of A: the half's own rows, then S's
    int nd = 0;                 // how many of them are the half's own
    // A triangle of M = A[rows, rows] (CSC; see stype), and per stored value its index into A's values.
    std::vector<int> colptr, rowind, gather;
    std::vector<double> values;
    int stype = -1;               // the triangle stored: M's lower one, then P M P^T's upper one
    cholmod_common common;
    cholmod_factor* L = nullptr;  // of P M P^T, P from CAMD with S constrained last
    std::vector<int> position;    // local index -> row of P M P^T
    std::vector<int> s_local;     // row of P M P^T minus nd -> S-local index
    Eigen::MatrixXd T;            // the factor's trailing #S by #S block, rows in S-local order

    Half(const SparseMatrix& A, std::vector<int> own, const std::vector<int>& separator, bool merge)
        : rows(std::move(own)), nd(static_cast<int>(rows.size())) {
        rows.insert(rows.end(), separator.begin(), separator.end());
        gather_lower_triangle(A);
        cholmod_start(&common);
        configure(common, merge);
        common.supernodal = CHOLMOD_SUPERNODAL;  // the trailing block is read from supernodes
        common.nmethods = 1;
        common.method[0].ordering = CHOLMOD_NATURAL;  // M is stored permuted already
        common.postorder = 0;  // a postorder could move S rows before own ones
        const int m = static_cast<int>(rows.size());
        std::vector<int> member(m, 1), perm(m);
        std::fill(member.begin(), member.begin() + nd, 0);
        cholmod_sparse M = view();
        if (cholmod_camd(&M, nullptr, 0, member.data(), perm.data(), &common)) {
            position.resize(m);
            for (int p = 0; p < m; ++p) position[perm[p]] = p;
            permute_to_upper_triangle();
            M = view();
            L = cholmod_analyze(&M, &common);
        }
        if (!L) {  // out of memory: the destructor will not run
            cholmod_finish(&common);
            throw std::bad_alloc();
        }
        s_local.resize(m - nd);
        for (int p = nd; p < m; ++p) s_local[p - nd] = perm[p] - nd;  // CAMD keeps set 1 (S) last
    }
    ~Half() {
        cholmod_free_factor(&L, &common);
        cholmod_finish(&common);
    }
    Half(const Half&) = delete;
    Half& operator=(const Half&) = delete;

    // Own rows and S's rows each keep A's order, so each column lists its own rows, then S's,
    // both sorted.
    void gather_lower_triangle(const SparseMatrix& A) {
        const int m = static_cast<int>(rows.size());
        std::vector<int> local(A.rows(), -1);
        for (int k = 0; k < m; ++k) local[rows[k]] = k;
        colptr.assign(1, 0);
        for (int k = 0; k < m; ++k) {
            for (int pass = 0; pass < 2; ++pass)
                for (SparseMatrix::InnerIterator it(A, rows[k]); it; ++it) {
                    const int i = local[it.row()];
                    if (i < k || (i < nd) != (pass == 0)) continue;  // upper triangle, outside, other pass
                    rowind.push_back(i);
                    gather.push_back(static_cast<int>(&it.value() - A.valuePtr()));
                }
            colptr.push_back(static_cast<int>(rowind.size()));
        }
        values.resize(rowind.size());
    }

    // The stored triangle becomes the upper one of P M P^T (P from `position`), columns sorted:
    // CHOLMOD's supernodal code reads that form in place, where a lower triangle (stype -1) or
    // a given order made it transpose M at every factorization (7% of its time at 312K faces).
    void permute_to_upper_triangle() {
        const int m = static_cast<int>(rows.size());
        const size_t nnz = rowind.size();
        std::vector<int> row(nnz), col(nnz);
        for (int k = 0; k < m; ++k)
            for (int q = colptr[k]; q < colptr[k + 1]; ++q) {
                const int a = position[rowind[q]], b = position[k];
                row[q] = std::min(a, b);
                col[q] = std::max(a, b);
            }
        // Two stable counting sorts, by row and then by column, leave each column's rows sorted.
        std::vector<int> by_row(nnz), order(nnz), start(m + 1);
        const auto bucket_starts = [&](const std::vector<int>& key) {
            std::fill(start.begin(), start.end(), 0);
            for (int k : key) ++start[k + 1];
            for (int k = 0; k < m; ++k) start[k + 1] += start[k];
        };
        bucket_starts(row);
        for (size_t q = 0; q < nnz; ++q) by_row[start[row[q]]++] = static_cast<int>(q);
        bucket_starts(col);
        for (int q : by_row) order[start[col[q]]++] = q;
        std::vector<int> sorted_rows(nnz), sorted_gather(nnz);
        colptr.assign(m + 1, 0);
        for (size_t q = 0; q < nnz; ++q) {
            sorted_rows[q] = row[order[q]];
            sorted_gather[q] = gather[order[q]];
            ++colptr[col[order[q]] + 1];
        }
        for (int k = 0; k < m; ++k) colptr[k + 1] += colptr[k];
        rowind = std::move(sorted_rows);
        gather = std::move(sorted_gather);
        stype = 1;
    }

    cholmod_sparse view() {
        cholmod_sparse M{};
        M.nrow = M.ncol = rows.size();
        M.nzmax = rowind.size();
        M.p = colptr.data();
        M.i = rowind.data();
        M.x = values.data();
        M.stype = stype;
        M.itype = CHOLMOD_INT;
        M.xtype = CHOLMOD_REAL;
        M.dtype = CHOLMOD_DOUBLE;
        M.sorted = 1;
        M.packed = 1;
        return M;
    }

    bool factorize(const SparseMatrix& A) {
        for (size_t k = 0; k < gather.size(); ++k) values[k] = A.valuePtr()[gather[k]];
        cholmod_sparse M = view();
        cholmod_factorize(&M, L, &common);
        if (common.status != CHOLMOD_OK || L->minor < L->n) return false;
        read_trailing_block();
        return true;
    }

    // T from the supernodal factor: the columns at or after nd, on and below the diagonal.
    void read_trailing_block() {
        const int ns = static_cast<int>(s_local.size());
        T = Eigen::MatrixXd::Zero(ns, ns);
        for (size_t s = 0; s < L->nsuper; ++s) {
            const Supernode n = supernode(*L, s);
            for (int j = std::max(n.first, nd); j < n.first + n.cols; ++j)
                for (int r = j - n.first; r < n.nrows; ++r)  // rows above the diagonal are padding
                    T(s_local[n.rows[r] - nd], j - nd) = n.at(r, j - n.first);
        }
    }

    // Forward substitution of [B_own; 0]: the own part is L_DD^{-1} B_own, the trailing part
    // -T^{-1} L_SD L_DD^{-1} B_own.
    RowMajorMatrix forward(const Eigen::MatrixXd& B) {
        RowMajorMatrix w = RowMajorMatrix::Zero(rows.size(), B.cols());
        for (int k = 0; k < nd; ++k) w.row(position[k]) = B.row(rows[k]);
        supernodal_forward(*L, w);
        return w;
    }

    // Back substitution with the trailing part set so that it returns x_S (S-local order):
    // the own part is then L_DD^{-T} (y_own - L_SD^T x_S) = A_DD^{-1} (B_own - A_DS x_S).
    void backward(RowMajorMatrix y, const Eigen::MatrixXd& xS, Eigen::MatrixXd& X) {
        y.bottomRows(T.rows()) = T.transpose() * xS;
        supernodal_backward(*L, y);
        for (int k = 0; k < nd; ++k) X.row(rows[k]) = y.row(position[k]);
    }

    void drop_numeric() {
        if (L->xtype != CHOLMOD_PATTERN) cholmod_change_factor(CHOLMOD_PATTERN, L->is_ll, L->is_super, 1, 1, L, &common);
        T.resize(0, 0);
    }
};

SplitCholesky::SplitCholesky(const SparseMatrix& A, const std::vector<signed char>& part, bool merge) {
    std::vector<int> own[2], local(A.rows(), -1);
    for (int i = 0; i < A.rows(); ++i) {
        if (part[i] == kSeparator) {
            local[i] = static_cast<int>(separator_.size());
            separator_.push_back(i);
        } else {
            own[part[i]].push_back(i);
        }
    }
    for (int col : separator_)
        for (SparseMatrix::InnerIterator it(A, col); it; ++it)
            if (local[it.row()] >= 0 && it.row() >= col) {
                schur_entries_.push_back({local[it.row()], local[col]});
                schur_values_.push_back(static_cast<int>(&it.value() - A.valuePtr()));
            }
    Partner::shared().on_both_cores([&](int h) { halves_[h] = std::make_unique<Half>(A, std::move(own[h]), separator_, merge); });
}

SplitCholesky::~SplitCholesky() = default;

bool SplitCholesky::factorize(const SparseMatrix& A) {
    bool ok[2] = {false, false};
    Partner::shared().on_both_cores([&](int h) { ok[h] = halves_[h]->factorize(A); });
    if (!ok[0] || !ok[1]) return false;
    const int ns = separator_size();
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(ns, ns);  // lower triangle used
    for (size_t k = 0; k < schur_entries_.size(); ++k)
        S(schur_entries_[k].first, schur_entries_[k].second) = -A.valuePtr()[schur_values_[k]];
    for (const auto& h : halves_) S.selfadjointView<Eigen::Lower>().rankUpdate(h->T);
    schur_.compute(S);
    return schur_.info() == Eigen::Success;
}

Eigen::MatrixXd SplitCholesky::solve(const Eigen::MatrixXd& B) const {
    RowMajorMatrix y[2];
    Partner::shared().on_both_cores([&](int h) { y[h] = halves_[h]->forward(B); });
    const int ns = separator_size();
    Eigen::MatrixXd rS(ns, B.cols());
    for (int s = 0; s < ns; ++s) rS.row(s) = B.row(separator_[s]);
    for (int h = 0; h < 2; ++h) rS.noalias() += halves_[h]->T * y[h].bottomRows(ns);
    const Eigen::MatrixXd xS = schur_.solve(rS);
    Eigen::MatrixXd X(B.rows(), B.cols());
    Partner::shared().on_both_cores([&](int h) { halves_[h]->backward(std::move(y[h]), xS, X); });
    for (int s = 0; s < ns; ++s) X.row(separator_[s]) = xS.row(s);
    return X;
}

void SplitCholesky::drop_numeric() {
    for (auto& h : halves_) h->drop_numeric();
    schur_ = Eigen::LLT<Eigen::MatrixXd>();
}

}  // namespace bfree
