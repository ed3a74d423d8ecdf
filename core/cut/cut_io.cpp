#include "core/cut/cut_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree {
namespace {

// Case-insensitive, as mesh extensions are (a CUT.TXT from Windows).
bool ends_with(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), s.end() - suffix.size(),
                      [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

std::vector<long> parse_ints(const std::string& name, const std::string& line, int line_no) {
    std::vector<long> out;
    std::istringstream in(line);
    std::string tok;
    while (in >> tok) {
        long v;
        auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        if (ec != std::errc() || ptr != tok.data() + tok.size())
            throw IoError(name + ": line " + std::to_string(line_no) + ": expected an integer, got " + quoted_excerpt(tok));
        out.push_back(v);
    }
    return out;
}

void check_index(const std::string& name, long v, int num_vertices, int line_no) {
    if (v < 0 || v >= num_vertices)
        throw IoError(name + ": line " + std::to_string(line_no) + ": vertex " + std::to_string(v) +
                      " out of range (mesh has " + std::to_string(num_vertices) + " vertices)");
}

EdgeList to_edges(const std::vector<std::pair<int, int>>& pairs) {
    EdgeList E(pairs.size(), 2);
    for (size_t k = 0; k < pairs.size(); ++k) E.row(k) << pairs[k].first, pairs[k].second;
    return E;
}

}  // namespace

CutFormat cut_format(const std::string& path) {
    if (ends_with(path, ".selection.txt")) return CutFormat::Selection;
    if (ends_with(path, ".paths")) return CutFormat::Paths;
    return CutFormat::EdgeList;
}

bool is_cut_file_name(const std::string& path) {
    for (const char* ext : {".cut", ".edges", ".txt", ".paths"})
        if (ends_with(path, ext)) return true;
    return false;
}

namespace {

CutFile parse_paths(const std::string& name, const std::string& content, int num_vertices) {
    std::istringstream in(content);
    std::string line;
    CutFile out;
    out.edges.resize(0, 2);
    for (int line_no = 1; std::getline(in, line); ++line_no) {
        std::string body = line.substr(0, line.find('#'));
        const size_t start = body.find_first_not_of(" \t");
        if (start == std::string::npos) continue;
        if (body.compare(start, 5, "path ") != 0)
            throw IoError(name + ": line " + std::to_string(line_no) + ": expected 'path v0 v1 ...'");
        std::vector<int> picks;
        for (long v : parse_ints(name, body.substr(start + 5), line_no)) {
            check_index(name, v, num_vertices, line_no);
            picks.push_back(int(v));
        }
        if (picks.size() < 2) throw IoError(name + ": line " + std::to_string(line_no) + ": a path needs two vertices");
        out.picks.push_back(picks);
    }
    return out;
}

}  // namespace

CutFile parse_cut_file(const std::string& name, const std::string& text, int num_vertices) {
    const std::string content(without_bom(text));
    if (cut_format(name) == CutFormat::Paths) return parse_paths(name, content, num_vertices);
    std::istringstream in(content);
    std::string line;
    std::vector<std::pair<int, int>> pairs;
    CutFile out;
    int line_no = 0;
    if (cut_format(name) == CutFormat::Selection) {
        std::vector<std::string> lines;
        while (std::getline(in, line)) lines.push_back(line);
        if (lines.empty()) throw IoError(name + ": empty selection file");
        lines.resize(3);  // missing trailing lines are empty selections
        const std::vector<long> verts = parse_ints(name, lines[0], 1);
        parse_ints(name, lines[1], 2);  // faces: validated as integers, unused
        const std::vector<long> ev = parse_ints(name, lines[2], 3);
        if (ev.size() % 2) throw IoError(name + ": line 3: odd number of edge vertex indices");
        for (long v : verts) check_index(name, v, num_vertices, 1);
        for (size_t k = 0; k < ev.size(); k += 2) {
            check_index(name, ev[k], num_vertices, 3);
            check_index(name, ev[k + 1], num_vertices, 3);
            pairs.push_back({int(ev[k]), int(ev[k + 1])});
        }
        if (pairs.empty())
            for (long v : verts) out.landmarks.push_back(int(v));
        out.edges = to_edges(pairs);
        return out;
    }
    while (std::getline(in, line)) {
        ++line_no;
        const std::string body = line.substr(0, line.find('#'));
        const std::vector<long> v = parse_ints(name, body, line_no);
        if (v.empty()) continue;
        if (v.size() != 2)
            throw IoError(name + ": line " + std::to_string(line_no) + ": expected 'i j', got " +
                          std::to_string(v.size()) + " numbers");
        check_index(name, v[0], num_vertices, line_no);
        check_index(name, v[1], num_vertices, line_no);
        if (v[0] == v[1]) throw IoError(name + ": line " + std::to_string(line_no) + ": edge from a vertex to itself");
        pairs.push_back({int(v[0]), int(v[1])});
    }
    out.edges = to_edges(pairs);
    return out;
}

CutFile read_cut_file(const std::string& path, int num_vertices) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) throw IoError(path + ": is a directory, not a cut file");
    // A device never ends (/dev/zero had grown without bound); files and pipes do.
    if (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status))
        throw IoError(path + ": is a device, not a cut file");
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot open cut file (missing or unreadable)");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse_cut_file(path, buffer.str(), num_vertices);
}

EdgeList checked_cut_edges(const std::string& name, const EdgeList& cut, const EdgeList& mesh_edges) {
    std::set<std::pair<int, int>> seen;
    std::vector<int> kept;
    for (int k = 0; k < cut.rows(); ++k) {
        if (find_edge(mesh_edges, cut(k, 0), cut(k, 1)) < 0)
            throw IoError(name + ": pair " + std::to_string(k + 1) + " (" + std::to_string(cut(k, 0)) + ", " +
                          std::to_string(cut(k, 1)) + ") is not an edge of the mesh");
        // An edge given twice, either way round, is one (its repeats had become paths of their own).
        if (seen.insert(std::minmax(cut(k, 0), cut(k, 1))).second) kept.push_back(k);
    }
    EdgeList out(Eigen::Index(kept.size()), 2);
    for (size_t i = 0; i < kept.size(); ++i) out.row(Eigen::Index(i)) = cut.row(kept[i]);
    return out;
}

std::string format_selection(const EdgeList& edges) {
    std::ostringstream out;
    out << "\n\n";
    for (int k = 0; k < edges.rows(); ++k) out << (k ? " " : "") << edges(k, 0) << " " << edges(k, 1);
    out << "\n";
    return out.str();
}

std::vector<std::vector<int>> joined_picks(const std::string& path, const CutFile& file, const EdgeGraph& graph) {
    std::vector<std::vector<int>> lines = file.picks;
    if (lines.empty() && file.edges.rows() == 0 && file.landmarks.size() >= 2) lines = {file.landmarks};  // the paper's cut
    std::vector<std::vector<int>> paths;
    try {
        for (const std::vector<int>& line : lines) paths.push_back(path_through(graph, line));
    } catch (const InvalidInputError& e) {
        throw IoError(path + ": " + e.what());
    }
    return paths;
}

std::string format_paths(const std::vector<std::vector<int>>& picks, const std::string& comment) {
    std::ostringstream out;
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line)) out << "# " << line << "\n";
    for (const auto& p : picks) {
        out << "path";
        for (int v : p) out << " " << v;
        out << "\n";
    }
    return out.str();
}

std::string format_edge_list(const EdgeList& edges, const std::string& comment) {
    std::ostringstream out;
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line)) out << "# " << line << "\n";
    for (int k = 0; k < edges.rows(); ++k) out << edges(k, 0) << " " << edges(k, 1) << "\n";
    return out.str();
}

}  // namespace bfree
