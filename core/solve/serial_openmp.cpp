#include "core/solve/serial_openmp.h"

#include <dlfcn.h>
#include <omp.h>

namespace bfree {
namespace {
thread_local int serial_depth = 0;
}

// Inactive OpenMP levels keep every team at one thread, for the entry points this file does not
// replace; GOMP_parallel below skips the team altogether.
SerialOpenMP::SerialOpenMP() : saved_levels_(omp_get_max_active_levels()) {
    omp_set_max_active_levels(0);
    ++serial_depth;
}

SerialOpenMP::~SerialOpenMP() {
    --serial_depth;
    omp_set_max_active_levels(saved_levels_);
}

}  // namespace bfree

// libgomp ends every parallel region, even a one-thread team, with a futex wake system call, and
// CHOLMOD 3.0.14's supernodal factorization (Debian 12) opens regions per supernode: 1.2M system
// calls in the 1.25M-face `bfree param`, which spent 3.1-4.9 s in the kernel, and its
// factorizations took 0.55 s each instead of 0.34 s. So inside a SerialOpenMP scope a region's
// body is called directly; CHOLMOD's bodies ask omp_get_num_threads() / omp_get_thread_num(),
// which outside a team give 1 and 0, so each runs all of its iterations (the factors are
// bit-identical). Outside such a scope, and for every other thread, libgomp's own entry point
// runs. This definition interposes libgomp's for the whole process (the executable's symbols
// come first); it is the only one CHOLMOD imports (`nm -D libcholmod.so.3`).
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
    if (bfree::serial_depth > 0) {
        fn(data);
        return;
    }
    using Entry = void (*)(void (*)(void*), void*, unsigned, unsigned);
    static const Entry libgomp = reinterpret_cast<Entry>(dlsym(RTLD_NEXT, "GOMP_parallel"));
    libgomp(fn, data, num_threads, flags);
}
