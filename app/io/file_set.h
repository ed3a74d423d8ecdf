#pragma once
// Formats made of several files (.gltf + .bin + .png, .obj + .mtl + .png) are written as one:
// every part goes to a temporary name first and only when all of them are complete are they
// renamed into place, so a failure leaves none of them behind (app/io/atomic_file.h does the
// same for one file).
#include <string>
#include <vector>

namespace bfree {

struct FilePart {
    std::string path;
    std::string bytes;
};

// Throws IoError naming the part that could not be written; then no part is left on disk
// (neither its temporary nor, before the renames start, any other).
void write_files_atomic(const std::vector<FilePart>& parts);

// The file name of `path` without directories, and `path` with its extension replaced.
std::string file_name_of(const std::string& path);
std::string replace_extension(const std::string& path, const std::string& ext);

}  // namespace bfree
