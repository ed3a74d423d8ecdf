#include "app/io/file_set.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/io/atomic_file.h"
#include "core/error.h"

namespace bfree {

namespace {

void remove_temps(const std::vector<FilePart>& parts) {
    for (const FilePart& p : parts) std::remove(temp_path_for(p.path).c_str());
}

void write_temp(const FilePart& part) {
    std::error_code ec;
    if (std::filesystem::is_directory(part.path, ec)) throw IoError(part.path + ": is a directory");
    std::ofstream out(temp_path_for(part.path), std::ios::binary);
    if (!out) throw IoError(part.path + ": cannot write (directory missing or not writable)");
    out.write(part.bytes.data(), std::streamsize(part.bytes.size()));
    out.flush();
    if (!out) throw IoError(part.path + ": write failed (disk full?)");
}

// Each part to its temporary, then each renamed into place; on a failure no temporary is left.
void rename_parts(const std::vector<FilePart>& parts) {
    try {
        for (const FilePart& p : parts) write_temp(p);
    } catch (const IoError&) {
        remove_temps(parts);
        throw;
    }
    for (const FilePart& p : parts) {
        std::error_code ec;
        std::filesystem::rename(temp_path_for(p.path), p.path, ec);
        if (ec) {
            remove_temps(parts);
            throw IoError(p.path + ": cannot rename into place: " + ec.message());
        }
    }
}

}  // namespace

void write_files_atomic(const std::vector<FilePart>& asked) {
    // A device or FIFO is written in place, once every other part is in place (rename_target).
    // One file alone goes through a link to the file it names; a set of files does not (an OBJ
    // written through a link elsewhere had its .mtl and .png beside the link, not beside it).
    std::vector<FilePart> parts;
    std::vector<const FilePart*> in_place;
    for (const FilePart& p : asked) {
        const std::string target = rename_target(p.path);
        if (target.empty()) {
            require_reader(p.path);
            in_place.push_back(&p);
        } else {
            parts.push_back({asked.size() == 1 ? target : p.path, p.bytes});
        }
    }
    rename_parts(parts);
    for (const FilePart* p : in_place)
        write_in_place(p->path, [&](std::ostream& out) { out.write(p->bytes.data(), std::streamsize(p->bytes.size())); });
}

std::string file_name_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string replace_extension(const std::string& path, const std::string& ext) {
    return std::filesystem::path(path).replace_extension(ext).string();
}

}  // namespace bfree
