#pragma once
// Typed exceptions of bfree's core. Messages name the function (or file) and the fact.
#include <stdexcept>
#include <string>
#include <string_view>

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

// A piece of a file's text for a message, in quotes: binary bytes would print as junk in a
// terminal or the viewer's alert, so a token that is mostly not printable is called "binary
// data", the odd byte of one that is becomes '?', and a long one is cut at 40 characters.
std::string quoted_excerpt(std::string_view text);

}  // namespace bfree
