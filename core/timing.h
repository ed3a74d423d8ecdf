#pragma once
// Wall-clock seconds for the stages' and solvers' reports.
#include <chrono>

namespace bfree {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace bfree
