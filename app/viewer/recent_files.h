#pragma once
// The Open dialog's recent files, kept in $XDG_CONFIG_HOME/bfree/recent.txt (else
// ~/.config/bfree/recent.txt), one path per line, newest first. Interactive sessions only:
// headless runs neither read nor write it.
#include <string>
#include <vector>

namespace bfree::viewer {

constexpr size_t kMaxRecent = 10;

// Empty when there is no file or no config directory.
std::vector<std::string> load_recent_files();
// Returns an empty string on success, else what went wrong.
std::string save_recent_files(const std::vector<std::string>& paths);
// Moves (or adds) `path` to the front, keeping at most kMaxRecent.
void remember_recent(std::vector<std::string>& recent, const std::string& path);

}  // namespace bfree::viewer
