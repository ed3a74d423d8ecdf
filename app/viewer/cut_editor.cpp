#include "app/viewer/cut_editor.h"

namespace bfree::viewer {

void CutEditor::push() {
    undo_.push_back(now_);
    redo_.clear();
}

bool CutEditor::pick(int v, const EdgeGraph& graph) {
    if (!drawing()) {
        push();
        now_.polylines.push_back({v});
        now_.picks.push_back(v);
        now_.open = true;
        return true;
    }
    const int from = last_pick();
    if (from == v) return false;
    const std::vector<int> path = graph.shortest_path(from, v);
    if (path.empty()) return false;
    push();
    auto& line = now_.polylines.back();
    line.insert(line.end(), path.begin() + 1, path.end());
    now_.picks.push_back(v);
    return true;
}

void CutEditor::new_polyline() {
    if (!drawing()) return;
    push();
    now_.open = false;
}

void CutEditor::set(std::vector<std::vector<int>> polylines, std::vector<int> picks) {
    push();
    now_ = {std::move(polylines), std::move(picks), false};
}

bool CutEditor::step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
    if (from.empty()) return false;
    to.push_back(now_);
    now_ = from.back();
    from.pop_back();
    return true;
}

void CutEditor::reset() {
    now_ = {};
    undo_.clear();
    redo_.clear();
}

}  // namespace bfree::viewer
