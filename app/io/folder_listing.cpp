#include "app/io/folder_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "app/io/mesh_loader.h"
#include "core/cut/cut_io.h"
#include "core/mesh/mesh_io.h"

namespace bfree {
namespace fs = std::filesystem;

namespace {

// Case-insensitive, with runs of digits by their value: mesh_2 before mesh_10.
int natural_compare(const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit((unsigned char)a[i]) && std::isdigit((unsigned char)b[j])) {
            size_t i1 = i, j1 = j;
            while (i1 < a.size() && a[i1] == '0') ++i1;  // leading zeros do not count
            while (j1 < b.size() && b[j1] == '0') ++j1;
            size_t i2 = i1, j2 = j1;
            while (i2 < a.size() && std::isdigit((unsigned char)a[i2])) ++i2;
            while (j2 < b.size() && std::isdigit((unsigned char)b[j2])) ++j2;
            if (i2 - i1 != j2 - j1) return i2 - i1 < j2 - j1 ? -1 : 1;
            if (const int c = a.compare(i1, i2 - i1, b, j1, j2 - j1); c != 0) return c;
            i = i2, j = j2;
            continue;
        }
        const int ca = std::tolower((unsigned char)a[i]), cb = std::tolower((unsigned char)b[j]);
        if (ca != cb) return ca < cb ? -1 : 1;
        ++i, ++j;
    }
    return i < a.size() ? 1 : j < b.size() ? -1 : 0;
}

bool before(const FolderEntry& a, const FolderEntry& b) {
    if (a.folder != b.folder) return a.folder;
    const int c = natural_compare(a.name, b.name);
    return c != 0 ? c < 0 : a.name < b.name;
}

}  // namespace

std::string browsed_folder(const std::string& typed) {
    std::error_code ec;
    fs::path p = typed.empty() ? fs::current_path(ec) : fs::path(typed);
    if (!fs::is_directory(p, ec)) p = p.parent_path();
    if (p.empty()) p = fs::current_path(ec);
    p = fs::absolute(p, ec).lexically_normal();
    std::string s = p.string();
    while (s.size() > 1 && s.back() == '/') s.pop_back();
    return s;
}

FolderListing list_folder(const std::string& folder, size_t max_entries) {
    FolderListing l;
    l.folder = folder;
    std::error_code ec;
    fs::directory_iterator it(folder, ec);  // (skip_permission_denied would list an unreadable folder as empty)
    if (ec) {
        l.error = folder + ": " + ec.message();
        return l;
    }
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) {
            l.error = folder + ": " + ec.message();
            break;
        }
        const std::string name = it->path().filename().string();
        std::error_code type_ec;
        const bool is_folder = it->is_directory(type_ec);  // follows links, as opening would
        const bool shown = name[0] != '.' && (is_folder || is_loadable_mesh(name) || is_cut_file_name(name));
        if (!shown) {
            ++l.others;
        } else {
            l.entries.push_back({name, is_folder});
        }
    }
    // Sorted before the cut, so that the folders and the first names are the ones kept.
    std::sort(l.entries.begin(), l.entries.end(), before);
    l.truncated = l.entries.size() > max_entries;
    if (l.truncated) l.entries.resize(max_entries);
    return l;
}

std::string typed_name(const std::string& typed) {
    std::error_code ec;
    if (typed.empty() || typed.back() == '/' || fs::is_directory(typed, ec)) return "";
    return fs::path(typed).filename().string();
}

bool name_matches(const FolderEntry& e, const std::string& prefix) {
    return e.name.size() >= prefix.size() && lowered(e.name.substr(0, prefix.size())) == lowered(prefix);
}

std::string completed_name(const FolderListing& l, const std::string& prefix) {
    const FolderEntry* first = nullptr;
    size_t common = 0;
    int matches = 0;
    for (const FolderEntry& e : l.entries) {
        if (!name_matches(e, prefix)) continue;
        if (!first) {
            first = &e;
            common = e.name.size();
        } else {
            size_t k = prefix.size();
            while (k < common && k < e.name.size() && std::tolower((unsigned char)e.name[k]) == std::tolower((unsigned char)first->name[k])) ++k;
            common = k;
        }
        ++matches;
    }
    if (!first) return prefix;
    if (matches == 1) return first->name + (first->folder ? "/" : "");
    // Where the matches differ only in case from the typed prefix on, the typed case is kept.
    return common > prefix.size() ? prefix + first->name.substr(prefix.size(), common - prefix.size()) : prefix;
}

}  // namespace bfree
