#pragma once
// What panels, shortcuts, mouse and scripts ask for; applied by the app after drawing, so a
// frame never changes the document halfway through.
#include <string>
#include <vector>

#include "core/pipeline/pipeline.h"

namespace bfree::viewer {

struct Action {
    enum class Type {
        OpenMesh,      // text: mesh path
        LoadCut,       // text: cut path
        SaveCut,       // text: cut path
        Run,
        Step,
        Reset,
        Cancel,
        SetParams,     // params
        PickVertex,    // index: vertex of the original mesh
        NewPolyline,
        Undo,
        Redo,
        ClearCut,
        AutoCut,       // index: landmarks, cut_holes
        Screenshot,    // text: PNG path, index: pane or -1 for the window
        Export,        // text: .glb/.gltf/.obj path, index: stage (settings from ViewState)
        FitAll,
    };
    Type type = Type::Run;
    int index = -1;
    std::string text;
    PipelineParams params;
    bool replace = false;  // SaveCut, Export: the user agreed to replace the files there
    bool cut_holes = false;  // AutoCut: every hole joined to the outer loop too (AutoCutOptions)
};

using Actions = std::vector<Action>;

inline Action auto_cut_action(int landmarks, bool cut_holes) {
    Action a;
    a.type = Action::Type::AutoCut;
    a.index = landmarks;
    a.cut_holes = cut_holes;
    return a;
}

inline Action make_action(Action::Type type, int index = -1, std::string text = {}) {
    Action a;
    a.type = type;
    a.index = index;
    a.text = std::move(text);
    return a;
}

}  // namespace bfree::viewer
