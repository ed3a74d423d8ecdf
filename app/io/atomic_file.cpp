#include "app/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"

namespace bfree {

std::string temp_path_for(const std::string& path) {
    const std::filesystem::path p(path);
    char name[64];
    std::snprintf(name, sizeof name, ".bfree.tmp-%ld-%016zx", long(::getpid()), std::hash<std::string>{}(p.filename().string()));
    return (p.parent_path() / name).string();
}

std::string rename_target(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);  // through links
    // Said before anything is written ("cannot rename into place: Is a directory" had come after).
    if (fs::is_directory(st)) throw IoError(path + ": is a directory, not a file to write");
    if (fs::exists(st) && !fs::is_regular_file(st)) return "";
    if (!fs::is_symlink(fs::symlink_status(path, ec)) || !fs::exists(st)) return path;  // a dangling link is replaced
    // A link into /proc or /dev (/dev/stdout, /proc/self/fd/1) is a stream, whatever it ends at:
    // renamed onto, a log that stdout was appended to had been replaced.
    for (fs::path p = path; fs::is_symlink(fs::symlink_status(p, ec)); ) {
        const fs::path next = fs::read_symlink(p, ec);
        if (ec) break;
        p = next.is_absolute() ? next : p.parent_path() / next;
        const std::string s = p.lexically_normal().string();
        if (s.rfind("/proc/", 0) == 0 || s.rfind("/dev/", 0) == 0) return "";
    }
    const fs::path target = fs::canonical(path, ec);
    return ec ? path : target.string();
}

void require_reader(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::status(path, ec).type() != std::filesystem::file_type::fifo) return;
    // Opened for writing, a FIFO no process reads blocks until one does: the run had hung.
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd < 0 && errno == ENXIO) throw IoError(path + ": a FIFO no process reads; start its reader first");
    if (fd >= 0) ::close(fd);
}

void write_in_place(const std::string& path, const std::function<void(std::ostream&)>& write) {
    require_reader(path);
    std::cout.flush();
    std::ofstream out(path, std::ios::binary | std::ios::app);
    if (!out) throw IoError(path + ": cannot write: " + std::strerror(errno));
    write(out);
    out.flush();
    if (!out) throw IoError(path + ": write failed");
}

void write_file_atomic(const std::string& asked, const std::function<void(std::ostream&)>& write) {
    if (asked.empty()) throw IoError("no file name given");  // had read ": cannot write: No such file"
    const std::string path = rename_target(asked);
    if (path.empty()) return write_in_place(asked, write);
    const std::string tmp = temp_path_for(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw IoError(asked + ": cannot write: " + std::strerror(errno));
        try {
            write(out);
        } catch (...) {  // nothing partial is left behind, whatever the writer threw
            out.close();
            std::remove(tmp.c_str());
            throw;
        }
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw IoError(asked + ": write failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw IoError(asked + ": cannot rename into place: " + ec.message());
    }
}

}  // namespace bfree
