// bfree-view: the desktop viewer. See README.md ("Viewer") and app/viewer/script.h.
#include <iostream>
#include <stdexcept>

#include "app/viewer/app.h"

int main(int argc, char** argv) {
    bfree::viewer::ViewerOptions options;
    try {
        options = bfree::viewer::parse_viewer_options(argc, argv);
    } catch (const std::invalid_argument& e) {
        if (*e.what()) std::cerr << "bfree-view: " << e.what() << "\n";
        std::cerr << bfree::viewer::viewer_usage();
        return *e.what() ? 1 : 0;
    }
    bfree::viewer::App app(options);
    return app.run();
}
