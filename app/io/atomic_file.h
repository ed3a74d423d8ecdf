#pragma once
// Writing files so that a failure never leaves a half-written file: write to a temporary name
// beside the target, then rename.
#include <functional>
#include <ostream>
#include <string>

namespace bfree {

// The temporary beside `path`: short, so that a target name near the 255-byte limit still has
// one (name + ".tmp-PID" had failed after the solve with "cannot write").
std::string temp_path_for(const std::string& path);

// Where an atomic write of `path` renames its temporary to: `path`, or the file a symbolic link
// there names (the link stays a link); empty for a device, FIFO or socket, or a link into /dev
// or /proc (/dev/stdout), which is written in place (a rename had made /dev/null a regular
// file). Throws IoError for a directory.
std::string rename_target(const std::string& path);

// Throws IoError when `path` is a FIFO that no process reads (writing would wait for one).
void require_reader(const std::string& path);

// Where rename_target says so: appended in place (/proc/self/fd/1 reopens the file stdout goes
// to, and truncated it had lost a `>> log`), after what this process printed to stdout.
void write_in_place(const std::string& path, const std::function<void(std::ostream&)>& write);

// Throws IoError naming `path` when it cannot be written.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace bfree
