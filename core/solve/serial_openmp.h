#pragma once
// Keeps CHOLMOD's OpenMP regions on the calling thread (core/solve only).

namespace bfree {

// CHOLMOD's supernodal code opens an OpenMP team of 4 for every large update; on this 2-core
// machine the teams cost more than they compute (measured at 1.25M faces: refactorization 2.0 s
// with them, 1.45 s without). While an object of this class lives, the OpenMP regions its
// thread opens run inline, as plain calls (serial_openmp.cpp says why not as 1-thread teams).
// Per thread: the other core's work keeps its own setting.
class SerialOpenMP {
  public:
    SerialOpenMP();
    ~SerialOpenMP();
    SerialOpenMP(const SerialOpenMP&) = delete;
    SerialOpenMP& operator=(const SerialOpenMP&) = delete;

  private:
    int saved_levels_;
};

}  // namespace bfree
