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
    std::vector<FolderEntry> entries;  // folders first, then files; each by name, case-insensitive, numbers by value
    int others = 0;                    // entries left out: files neither meshes nor cut files, hidden ones (".name")
    bool truncated = false;            // more than the limit asked for: the first ones in this order kept
    std::string error;                 // empty, or why the folder could not be read
};

// The folder a typed path browses: the path when it names a folder, else the folder it is in
// (a half-typed name's); the current directory for "" or a bare name. Absolute, no trailing '/'.
std::string browsed_folder(const std::string& typed);

// Never throws: an unreadable or missing folder comes back with `error` set.
FolderListing list_folder(const std::string& folder, size_t max_entries = 2000);

// The part of a typed path after its folder: what the listing is filtered by ("" for a path
// that names a folder, or ends in '/').
std::string typed_name(const std::string& typed);

// Whether an entry's name starts with `prefix`, case-insensitively (as the filter shows them).
bool name_matches(const FolderEntry& e, const std::string& prefix);

// Tab completion: `prefix` extended as far as every matching entry agrees (a folder's name
// with its '/' when it is the only match); `prefix` itself when nothing matches.
std::string completed_name(const FolderListing& l, const std::string& prefix);

}  // namespace bfree
