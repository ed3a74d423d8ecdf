#pragma once
// What the viewer's Open dialog browses: a folder's subfolders and the files bfree opens
// (meshes and cut files, by name). Plain std::filesystem, so that it is tested without a window.
#include <string>
#include <vector>

namespace bfree {

struct FolderEntry {
    std::string name;  // without the folder
    bool folder = false;
};

struct FolderListing {
    std::string folder;                // absolute, as listed
    std::vector<FolderEntry> entries;  // folders first, then files; each group by name, case-insensitive
    int others = 0;                    // files left out: neither meshes nor cut files, or hidden (".name")
    bool truncated = false;            // more than the limit asked for
    std::string error;                 // empty, or why the folder could not be read
};

// The folder a typed path browses: the path when it names a folder, else the folder it is in
// (a half-typed name's); the current directory for "" or a bare name. Absolute, no trailing '/'.
std::string browsed_folder(const std::string& typed);

// Never throws: an unreadable or missing folder comes back with `error` set.
FolderListing list_folder(const std::string& folder, size_t max_entries = 2000);

}  // namespace bfree
