#pragma once
// Writing files so that a failure never leaves a half-written file: write to a temporary name
// beside the target, then rename.
#include <functional>
#include <ostream>
#include <string>

namespace bfree {

// Throws IoError naming `path` when it cannot be written.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace bfree
