#pragma once
// Per-face loops run on all cores only above this size: below it, waking OpenMP threads costs
// more than the loop (measured: 891 faces took 0.13 s with 2 threads, 0.011 s with one).
namespace bfree {
constexpr int kParallelMinFaces = 20000;
}  // namespace bfree
