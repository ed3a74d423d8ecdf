#include "app/viewer/options.h"

#include <stdexcept>

namespace bfree::viewer {
namespace {

int to_int(const std::string& flag, const std::string& v) {
    try {
        size_t used = 0;
        const int n = std::stoi(v, &used);
        if (used == v.size()) return n;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(flag + " needs a number, got '" + v + "'");
}

void parse_size(const std::string& v, ViewerOptions& o) {
    const auto x = v.find('x');
    if (x == std::string::npos) throw std::invalid_argument("--size must be WxH, got '" + v + "'");
    o.width = to_int("--size", v.substr(0, x));
    o.height = to_int("--size", v.substr(x + 1));
    if (o.width < 200 || o.height < 150 || o.width > 8192 || o.height > 8192)
        throw std::invalid_argument("--size out of range (200x150 .. 8192x8192): " + v);
}

}  // namespace

const char* viewer_usage() {
    return "usage: bfree-view [MESH] [--cut FILE | --no-cut] [--script FILE] [--screenshot OUT.png] [--frames N]\n"
           "                  [--size WxH] [--panes 1|2|4] [--stage S] [--color checker|qc|area|angle]\n"
           "                  [--timing] [--print-layout] [--timeout SECONDS]\n";
}

ViewerOptions parse_viewer_options(int argc, char** argv) {
    ViewerOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--cut") o.cut = value();
        else if (a == "--script") o.script = value();
        else if (a == "--screenshot") o.screenshot = value();
        else if (a == "--frames") o.frames = to_int(a, value());
        else if (a == "--size") parse_size(value(), o);
        else if (a == "--panes") o.panes = to_int(a, value());
        else if (a == "--stage") o.stage = value();
        else if (a == "--color") o.color = value();
        else if (a == "--timeout") o.timeout_s = to_int(a, value());
        else if (a == "--no-cut") o.no_cut = true;
        else if (a == "--timing") o.timing = true;
        else if (a == "--print-layout") o.print_layout = true;
        else if (a == "-h" || a == "--help") throw std::invalid_argument("");
        else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
        else if (o.mesh.empty()) o.mesh = a;
        else throw std::invalid_argument("more than one MESH: " + a);
    }
    if (o.no_cut && !o.cut.empty()) throw std::invalid_argument("--cut and --no-cut exclude each other");
    if (o.panes != 1 && o.panes != 2 && o.panes != 4) throw std::invalid_argument("--panes must be 1, 2 or 4");
    if (o.color != "checker" && o.color != "qc" && o.color != "area" && o.color != "angle")
        throw std::invalid_argument("--color must be checker|qc|area|angle, got '" + o.color + "'");
    return o;
}

}  // namespace bfree::viewer
