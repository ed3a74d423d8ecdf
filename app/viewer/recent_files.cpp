#include "app/viewer/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace bfree::viewer {
namespace {

std::filesystem::path recent_path() {
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        return std::filesystem::path(xdg) / "bfree" / "recent.txt";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".config" / "bfree" / "recent.txt";
    return {};
}

}  // namespace

std::vector<std::string> load_recent_files() {
    std::vector<std::string> out;
    const auto path = recent_path();
    if (path.empty()) return out;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line) && out.size() < kMaxRecent;)
        if (!line.empty()) out.push_back(line);
    return out;
}

std::string save_recent_files(const std::vector<std::string>& paths) {
    const auto path = recent_path();
    if (path.empty()) return "";
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path);
    for (const std::string& p : paths) out << p << "\n";
    if (!out) return path.string() + ": cannot write the recent files list";
    return "";
}

void remember_recent(std::vector<std::string>& recent, const std::string& path) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

}  // namespace bfree::viewer
