#pragma once
// A cut's edges split at branch points and ends into chains: the runs a user sees as one seam
// (one colour per chain in the viewer) and draws or undoes as one path.
#include <vector>

#include "core/mesh/topology.h"

namespace bfree {

struct EdgeChains {
    std::vector<int> chain;                   // #E chain of each edge of the input
    std::vector<std::vector<int>> polylines;  // per chain, its vertices in order (a closed chain repeats its first)
};

// edges: #E by 2 vertex pairs (each edge once), vertices below num_vertices.
EdgeChains edge_chains(const EdgeList& edges, int num_vertices);

}  // namespace bfree
