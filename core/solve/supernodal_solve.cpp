#include "core/solve/supernodal_solve.h"

#include <vector>

namespace bfree {

Supernode supernode(const cholmod_factor& L, size_t s) {
    const int* super = static_cast<const int*>(L.super);
    const int* pi = static_cast<const int*>(L.pi);
    const int* px = static_cast<const int*>(L.px);
    return {super[s], super[s + 1] - super[s], pi[s + 1] - pi[s], static_cast<const int*>(L.s) + pi[s],
            static_cast<const double*>(L.x) + px[s]};
}

namespace {

// The loops below take four columns of a supernode at once, so that each pass over its rows
// reads t once for four columns and keeps 4K independent sums (one column at a time, the
// backward solve waited on its two sums' additions).
constexpr int kBlock = 4;

// t (#below by K, row-major) += the block's rows below the diagonal times xs (cols by K).
template <int K>
void add_below_diagonal(const Supernode& n, const double* xs, double* t) {
    const int below = n.below();
    int j = 0;
    for (; j + kBlock <= n.cols; j += kBlock) {
        const double* l[kBlock];
        double x[kBlock][K];
        for (int b = 0; b < kBlock; ++b) {
            l[b] = n.below_diagonal(j + b);
            for (int c = 0; c < K; ++c) x[b][c] = xs[(j + b) * K + c];
        }
        for (int i = 0; i < below; ++i)
            for (int c = 0; c < K; ++c)
                t[i * K + c] += l[0][i] * x[0][c] + l[1][i] * x[1][c] + l[2][i] * x[2][c] + l[3][i] * x[3][c];
    }
    for (; j < n.cols; ++j) {
        const double* l = n.below_diagonal(j);
        for (int i = 0; i < below; ++i)
            for (int c = 0; c < K; ++c) t[i * K + c] += l[i] * xs[j * K + c];
    }
}

// xs (cols by K) -= the transpose of the block's rows below the diagonal times t.
template <int K>
void subtract_below_diagonal_transposed(const Supernode& n, const double* t, double* xs) {
    const int below = n.below();
    int j = 0;
    for (; j + kBlock <= n.cols; j += kBlock) {
        const double* l[kBlock];
        double sum[kBlock][K] = {};
        for (int b = 0; b < kBlock; ++b) l[b] = n.below_diagonal(j + b);
        for (int i = 0; i < below; ++i)
            for (int c = 0; c < K; ++c) {
                const double v = t[i * K + c];
                for (int b = 0; b < kBlock; ++b) sum[b][c] += l[b][i] * v;
            }
        for (int b = 0; b < kBlock; ++b)
            for (int c = 0; c < K; ++c) xs[(j + b) * K + c] -= sum[b][c];
    }
    for (; j < n.cols; ++j) {
        const double* l = n.below_diagonal(j);
        double sum[K] = {};
        for (int i = 0; i < below; ++i)
            for (int c = 0; c < K; ++c) sum[c] += l[i] * t[i * K + c];
        for (int c = 0; c < K; ++c) xs[j * K + c] -= sum[c];
    }
}

// X: #rows(L) by K, row-major.
template <int K>
void forward(const cholmod_factor& L, double* X) {
    std::vector<double> t;
    for (size_t s = 0; s < L.nsuper; ++s) {
        const Supernode n = supernode(L, s);
        double* xs = X + static_cast<size_t>(n.first) * K;
        for (int j = 0; j < n.cols; ++j) {  // the diagonal block, column by column
            const double d = n.at(j, j);
            for (int c = 0; c < K; ++c) xs[j * K + c] /= d;
            for (int i = j + 1; i < n.cols; ++i)
                for (int c = 0; c < K; ++c) xs[i * K + c] -= n.at(i, j) * xs[j * K + c];
        }
        if (n.below() == 0) continue;
        t.assign(static_cast<size_t>(n.below()) * K, 0.0);
        add_below_diagonal<K>(n, xs, t.data());
        for (int i = 0; i < n.below(); ++i) {
            double* x = X + static_cast<size_t>(n.rows[n.cols + i]) * K;
            for (int c = 0; c < K; ++c) x[c] -= t[i * K + c];
        }
    }
}

template <int K>
void backward(const cholmod_factor& L, double* X) {
    std::vector<double> t;
    for (size_t s = L.nsuper; s-- > 0;) {
        const Supernode n = supernode(L, s);
        double* xs = X + static_cast<size_t>(n.first) * K;
        if (n.below() > 0) {
            t.resize(static_cast<size_t>(n.below()) * K);
            for (int i = 0; i < n.below(); ++i) {
                const double* x = X + static_cast<size_t>(n.rows[n.cols + i]) * K;
                for (int c = 0; c < K; ++c) t[i * K + c] = x[c];
            }
            subtract_below_diagonal_transposed<K>(n, t.data(), xs);
        }
        for (int j = n.cols - 1; j >= 0; --j) {  // the diagonal block's transpose, bottom up
            for (int i = j + 1; i < n.cols; ++i)
                for (int c = 0; c < K; ++c) xs[j * K + c] -= n.at(i, j) * xs[i * K + c];
            const double d = n.at(j, j);
            for (int c = 0; c < K; ++c) xs[j * K + c] /= d;
        }
    }
}

// Two columns (the pipeline's u and v) at once; any other count one column at a time.
template <void (*Two)(const cholmod_factor&, double*), void (*One)(const cholmod_factor&, double*)>
void each_column(const cholmod_factor& L, RowMajorMatrix& X) {
    if (X.cols() == 2) {
        Two(L, X.data());
        return;
    }
    Eigen::VectorXd column;
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
        column = X.col(c);
        One(L, column.data());
        X.col(c) = column;
    }
}

}  // namespace

void supernodal_forward(const cholmod_factor& L, RowMajorMatrix& X) { each_column<forward<2>, forward<1>>(L, X); }

void supernodal_backward(const cholmod_factor& L, RowMajorMatrix& X) { each_column<backward<2>, backward<1>>(L, X); }

Eigen::MatrixXd supernodal_solve(const cholmod_factor& L, const Eigen::MatrixXd& B) {
    const int* perm = static_cast<const int*>(L.Perm);
    RowMajorMatrix X(B.rows(), B.cols());
    for (Eigen::Index k = 0; k < B.rows(); ++k) X.row(k) = B.row(perm ? perm[k] : k);
    supernodal_forward(L, X);
    supernodal_backward(L, X);
    Eigen::MatrixXd out(B.rows(), B.cols());
    for (Eigen::Index k = 0; k < B.rows(); ++k) out.row(perm ? perm[k] : k) = X.row(k);
    return out;
}

}  // namespace bfree
