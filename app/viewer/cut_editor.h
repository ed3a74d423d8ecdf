#pragma once
// The cut being drawn: polylines of mesh vertices (each the chain of shortest paths between the
// user's picks), with undo/redo. Pure data, no GL: the app turns it into an edge list.
#include <vector>

#include "core/cut/dijkstra.h"

namespace bfree::viewer {

class CutEditor {
  public:
    const std::vector<std::vector<int>>& polylines() const { return now_.polylines; }
    const std::vector<int>& picks() const { return now_.picks; }
    // Whether the last polyline is still open: the next pick extends it.
    bool drawing() const { return now_.open && !now_.polylines.empty(); }
    int last_pick() const { return drawing() ? now_.polylines.back().back() : -1; }

    // Extends the open polyline by the shortest path to v, or starts a new one at v.
    // Returns false (and changes nothing) when v is unreachable from the last pick.
    bool pick(int v, const EdgeGraph& graph);
    void new_polyline();
    // Replaces everything (a loaded file, an auto cut); undoable.
    void set(std::vector<std::vector<int>> polylines, std::vector<int> picks);
    void clear() { set({}, {}); }
    bool undo() { return step_history(undo_, redo_); }
    bool redo() { return step_history(redo_, undo_); }
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    // Forgets the history too (a new mesh).
    void reset();

    EdgeList edges() const { return polyline_edges(now_.polylines); }

  private:
    struct Snapshot {
        std::vector<std::vector<int>> polylines;
        std::vector<int> picks;
        bool open = false;
    };
    void push();
    // Moves the current state onto `to` and the last of `from` into place.
    bool step_history(std::vector<Snapshot>& from, std::vector<Snapshot>& to);
    Snapshot now_;
    std::vector<Snapshot> undo_, redo_;
};

}  // namespace bfree::viewer
