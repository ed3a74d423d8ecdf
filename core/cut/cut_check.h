#pragma once
// What a cut will produce, before cutting: the topology of the result and, when it is not a
// disk (holes allowed), why and what to do.
#include <string>

#include "core/mesh/validate.h"
#include "core/mesh/topology.h"

namespace bfree {

struct CutCheck {
    MeshReport after;        // inspect() of the cut mesh
    bool is_disk = false;    // one piece, genus 0, at least one boundary loop (holes allowed;
                             // the message warns about annuli and interior slits)
    int cut_edges = 0;
    int pieces = 1;          // connected pieces of the mesh before the cut: more than 1, no cut helps
    std::string message;     // "disk", "disk with 2 holes", or what is wrong and what to do
};

// edges: #E by 2 vertex pairs, each an edge of mesh (else InvalidInputError).
CutCheck check_cut(const Mesh& mesh, const EdgeList& edges);

}  // namespace bfree
