#pragma once
// Typed exceptions of bfree's core. Messages name the function (or file) and the fact.
#include <stdexcept>
#include <string>

namespace bfree {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The caller passed something the function cannot work with (bad index, NaN, wrong shape).
class InvalidInputError : public Error {
  public:
    using Error::Error;
};

// The mesh is the wrong kind of surface for the operation (closed, annulus, non-manifold...).
class TopologyError : public Error {
  public:
    using Error::Error;
};

// A linear solve failed: factorization, residual or non-finite result.
class SolverError : public Error {
  public:
    using Error::Error;
};

// A file could not be read, parsed or written.
class IoError : public Error {
  public:
    using Error::Error;
};

// A long computation stopped because its caller asked it to (not a failure).
class CancelledError : public Error {
  public:
    using Error::Error;
};

}  // namespace bfree
