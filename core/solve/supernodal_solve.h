#pragma once
// Triangular solves with CHOLMOD's supernodal LL^T factor for a few right-hand sides
// (core/solve only). CHOLMOD's own (cholmod_solve) calls BLAS twice per supernode; with two
// columns and a mesh's small supernodes, OpenBLAS's packing and locking are most of its time
// (perf, 312K faces: 19% in pthread mutexes, 25% packing). These are plain loops over the
// supernodes' dense blocks instead: a split solve at 312K faces takes 0.017 s against
// 0.029 s, and 0.084 s at 1.25M, where it streams the factor at about 10 GB/s.
#include <cholmod.h>

#include <Eigen/Dense>

namespace bfree {

// Supernode s of a numeric supernodal factor: its dense block holds rows `rows` (the first `cols`
// are its own columns first..first+cols-1, in order), column-major with leading dimension nrows;
// the entries above the diagonal of the top cols by cols block are padding.
struct Supernode {
    int first, cols, nrows;
    const int* rows;
    const double* values;
    double at(int r, int c) const { return values[static_cast<size_t>(c) * nrows + r]; }
    const double* below_diagonal(int c) const { return values + static_cast<size_t>(c) * nrows + cols; }
    int below() const { return nrows - cols; }
};
Supernode supernode(const cholmod_factor& L, size_t s);

// #rows(L) by k, one row per row of the factor (its permuted order).
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// X <- L^{-1} X, for a numeric supernodal LL^T factor.
void supernodal_forward(const cholmod_factor& L, RowMajorMatrix& X);
// X <- L^{-T} X.
void supernodal_backward(const cholmod_factor& L, RowMajorMatrix& X);
// A^{-1} B for A = P^T L L^T P, with the factor's fill-reducing order Perm as P.
Eigen::MatrixXd supernodal_solve(const cholmod_factor& L, const Eigen::MatrixXd& B);

}  // namespace bfree
