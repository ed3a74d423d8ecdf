#pragma once
// The process's BLAS for bfree's sparse factorizations (CHOLMOD, UMFPACK).

namespace bfree {

// Sets the BLAS to one thread and ends its idle worker threads (OpenBLAS; blas.cpp has the
// numbers). Made once per process; every caller of CHOLMOD or UMFPACK in bfree calls it
// first (cholmod_settings.h's configure() does), so no BLAS call can run while it does.
void configure_blas();

}  // namespace bfree
