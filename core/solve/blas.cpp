#include "core/solve/blas.h"

#include <dlfcn.h>

#include <mutex>

namespace bfree {

// Threads only: memory is the executables' choice (jemalloc with huge pages,
// app/common/allocator.cpp).
void configure_blas() {
    static std::once_flag once;
    std::call_once(once, [] {
        // OpenBLAS (Debian's default libblas.so.3) spins a thread per core in every call; with
        // two factorizations at once (SolverCache::prefactor) the spinning threads took each
        // from 2.1 s to 5.2 s at 1.25M faces, and alone a second thread gains under 3%. Looked
        // up by name, as other BLAS builds do not have it.
        using SetThreads = void (*)(int);
        if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
        // Its pthread build has started those threads at load time, and each spins (sched_yield)
        // for its timeout, about 0.1 s, before it sleeps: a core taken from the pipeline and
        // the repair in every short run (perf: a quarter of `bfree param head --repair`'s
        // samples). With one thread set they have no more work, so they are ended here. No
        // other thread can be inside bfree's BLAS calls yet, as each of them calls this first
        // and call_once makes it wait. (A later openblas_set_num_threads would start them again.)
        using Shutdown = int (*)();
        if (auto stop = reinterpret_cast<Shutdown>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) stop();
    });
}

}  // namespace bfree
