#pragma once
// CHOLMOD settings every factorization of bfree shares (core/solve only).
#include <Eigen/CholmodSupport>

#include "core/ops/stiffness.h"
#include "core/solve/blas.h"
#include "core/solve/serial_openmp.h"

namespace bfree {

// Larger supernodes than CHOLMOD's defaults (nrelax 4/16/48, zrelax 0.8/0.1/0.05): a mesh
// Laplacian's supernodes are small, and merging more of them trades explicit zeros for dense
// BLAS-3 updates. Measured at 1.25M faces (one core): refactorization 1.35 s -> 0.95 s with
// 16/32/64 and 0.9/0.3/0.1; the factor grows from 47M to 61M stored values (375 -> 486 MB).
// 16/64/128 gave 0.81 s but 82M values: two factors at once would then pass 1.3 GB.
inline void merge_supernodes(cholmod_common& c) {
    c.nrelax[0] = 16;
    c.nrelax[1] = 32;
    c.nrelax[2] = 64;
    c.zrelax[0] = 0.9;
    c.zrelax[1] = 0.3;
    c.zrelax[2] = 0.1;
}

// bfree's CHOLMOD settings: silent (failures are reported as SolverError, not printed) and,
// when `merge`, with merge_supernodes(); the BLAS configured first.
inline void configure(cholmod_common& c, bool merge) {
    configure_blas();
    c.print = 0;
    if (merge) merge_supernodes(c);
}

// Eigen's CHOLMOD wrapper with access to the factor, for solves with parts of it.
class Cholmod : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
  public:
    cholmod_factor* factor() { return m_cholmodFactor; }
    // Takes a copy of `other`'s symbolic analysis, as if analyzePattern() had made it: two
    // numeric factorizations of one pattern may then run side by side. False when out of memory.
    bool adopt_analysis(Cholmod& other) {
        cholmod_factor* copy = cholmod_copy_factor(other.m_cholmodFactor, &cholmod());
        if (!copy) return false;
        if (copy->xtype != CHOLMOD_PATTERN) cholmod_change_factor(CHOLMOD_PATTERN, copy->is_ll, copy->is_super, 1, 1, copy, &cholmod());
        if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
        m_cholmodFactor = copy;
        m_info = Eigen::Success;
        m_analysisIsOk = true;
        m_factorizationIsOk = false;
        return true;
    }
};

}  // namespace bfree
