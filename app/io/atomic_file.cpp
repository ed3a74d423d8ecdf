#include "app/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.h"

namespace bfree {

std::string temp_path_for(const std::string& path) {
    const std::filesystem::path p(path);
    char name[64];
    std::snprintf(name, sizeof name, ".bfree.tmp-%ld-%016zx", long(::getpid()), std::hash<std::string>{}(p.filename().string()));
    return (p.parent_path() / name).string();
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
    // Said before anything is written ("cannot rename into place: Is a directory" had come after).
    std::error_code dir_ec;
    if (std::filesystem::is_directory(path, dir_ec)) throw IoError(path + ": is a directory, not a file to write");
    const std::string tmp = temp_path_for(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw IoError(path + ": cannot write: " + std::strerror(errno));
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
            throw IoError(path + ": write failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw IoError(path + ": cannot rename into place: " + ec.message());
    }
}

}  // namespace bfree
