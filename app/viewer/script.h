#pragma once
// Headless scripts: one command per line, words separated by spaces, `#` comments.
//   pick V...            pick vertices (cut tool); each extends the open polyline
//   preview V            show the live path from the last pick to V (as when hovering V)
//   newpath | undo | redo | clear | autocut auto|K [holes] | cuttool on|off | rerun on|off (after edits)
//   waitpicks N | waitdone STAGE | waitmesh NAME   (wait until the cut has N picks / STAGE is
//                                  done / the open mesh's path ends with NAME)
//   layout                         print the panes' and named widgets' rectangles (for xdotool)
//   run | step | reset | wait | cancel (wait: until the background pipeline is idle)
//   panes N | stage PANE S | view PANE 3d|uv | color checker|qc|area|angle
//   wireframe on|off | flat on|off | marks on|off | cells N (4..120) | style checker|grid | lock on|off
//   qclog on|off (QC on a log scale, 1 to each stage's max)
//   orbit PANE YAW PITCH (degrees) | zoom PANE F (0.001..1000) | fit | plot histogram|area|angle (the statistics tab)
//   open MESH | loadcut FILE | savecut FILE | drop FILE...   (drop: as if dropped on the window)
//   set holes natural|fill | set weights cotan|mean-value | set tensor inverse|literal | set fixed-qh on|off
//   set spacing arc-length|uniform|sqrt-length | set refine N | set refine-from free-conformal|free-qh
//   set repair on|off | set repair-from auto|STAGE | set repair-polish on|off | set repair-whole-chart settled|input
//   export FILE [STAGE] [none|qc|area]   textured .glb/.gltf/.obj (app/io/export_file.h); STAGE
//                                      default: the final stage (the last computed, as the CLI's -o)
//   screenshot FILE [PANE]             (waits for the pipeline first; PANE 1-based)
//   screenshot-now FILE                the window at once, even while the pipeline runs
//   waitrunning STAGE                  until the running job is at STAGE; the next command follows at once
//   help on|off | openui [PATH]        the shortcut overlay, the Open dialog
//   frames N                           render N frames (timed: --timing prints ms per frame)
//   spin PANE|all N                    N timed frames orbiting one pane (or all) 2 degrees each
//   print                              write the cut check, options, stage states and messages to stdout
#include <string>
#include <vector>

namespace bfree::viewer {

struct ScriptCommand {
    int line = 0;
    std::vector<std::string> words;  // non-empty
};

// Throws std::runtime_error naming the file when it cannot be read.
std::vector<ScriptCommand> read_script(const std::string& path);

}  // namespace bfree::viewer
