#pragma once
// CHOLMOD settings every factorization of bfree shares (core/solve only).
#include <Eigen/CholmodSupport>
#include <omp.h>

#include "core/ops/stiffness.h"

namespace bfree {

// CHOLMOD's supernodal code opens an OpenMP team of 4 for every large update; on this 2-core
// machine the teams cost more than they compute (measured at 1.25M faces: refactorization 2.0 s
// with them, 1.45 s without). The ICV is per thread, so this only serializes the CHOLMOD calls
// of the thread that holds it.
class SerialOpenMP {
  public:
    SerialOpenMP() : saved_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }
    ~SerialOpenMP() { omp_set_max_active_levels(saved_); }
    SerialOpenMP(const SerialOpenMP&) = delete;
    SerialOpenMP& operator=(const SerialOpenMP&) = delete;

  private:
    int saved_;
};

// Larger supernodes than CHOLMOD's defaults (nrelax 4/16/48, zrelax 0.8/0.1/0.05): a mesh
// Laplacian's supernodes are small, and merging more of them trades explicit zeros for dense
// BLAS-3 updates. Measured (one core, cut camel Loop-subdivided) for a matrix of `rows` rows:
// - at 628K rows, 16/32/64 and 0.9/0.3/0.1 refactor in 0.95 s instead of 1.35 s, the factor
//   growing from 47M to 61M stored values (375 -> 486 MB); 16/64/128 gave 0.81 s but 82M values,
//   too many with two factors alive;
// - below 100K rows memory is no concern, and 32/64/128 pays again: 10K rows 0.0097 -> 0.0070 s,
//   40K rows 0.041 -> 0.031 s (157K rows: 0.19 -> 0.155 s, but 12.6M -> 17.8M values).
inline void merge_supernodes(cholmod_common& c, long rows) {
    const bool small = rows < 100000;
    c.nrelax[0] = small ? 32 : 16;
    c.nrelax[1] = small ? 64 : 32;
    c.nrelax[2] = small ? 128 : 64;
    c.zrelax[0] = 0.9;
    c.zrelax[1] = 0.3;
    c.zrelax[2] = 0.1;
}

// Eigen's CHOLMOD wrapper with access to the factor, for solves with parts of it.
class Cholmod : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
  public:
    cholmod_factor* factor() { return m_cholmodFactor; }
};

}  // namespace bfree
