#pragma once
// Command line of bfree-view.
#include <optional>
#include <string>

namespace bfree::viewer {

struct ViewerOptions {
    std::string mesh;        // empty: the bundled default mesh with its cut
    std::string cut;
    bool no_cut = false;     // --no-cut: not even MESH.cut beside the mesh
    std::string script;      // line-based command file (script.h)
    std::string screenshot;  // headless: render, save this PNG, exit
    int frames = 0;          // headless: frames to render (0: interactive unless screenshot/script)
    int width = 1280, height = 800;
    int panes = 4;
    std::string stage;       // stage of pane 1 (the others follow it)
    std::string color = "checker";
    bool timing = false;     // print ms per frame at exit
    bool print_layout = false;  // print widget rectangles after the first frames, headless (for xdotool tests)
    int timeout_s = 60;      // headless: give up after this many seconds
    bool headless() const { return !screenshot.empty() || !script.empty() || frames > 0 || print_layout; }
};

// Throws std::invalid_argument with a usage message on bad arguments.
ViewerOptions parse_viewer_options(int argc, char** argv);
const char* viewer_usage();

}  // namespace bfree::viewer
