#include "app/viewer/script.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/mesh/mesh_io.h"

namespace bfree::viewer {

std::vector<ScriptCommand> read_script(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open script");
    std::vector<ScriptCommand> out;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (line == 1) text = std::string(without_bom(text));
        const auto hash = text.find('#');
        if (hash != std::string::npos) text.resize(hash);
        std::istringstream words(text);
        ScriptCommand cmd{line, {}};
        for (std::string w; words >> w;) cmd.words.push_back(w);
        if (!cmd.words.empty()) out.push_back(std::move(cmd));
    }
    return out;
}

}  // namespace bfree::viewer
