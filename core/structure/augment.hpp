#pragma once
// Growing an existing matching: augmenting paths from chosen equations only.
// Matched variables stay matched (an augmenting path never unmatches), which
// is what initialization relies on: the DAE's own matching is kept and the
// initial conditions take the variables left over.
#include <vector>

#include "core/structure/bipartite_graph.hpp"

namespace causeway::structure {

// Tries to match each equation of `equations` (unmatched ones) by an
// augmenting path; `matching` is sized to the graph and updated in place.
// Returns the equations that could not be matched.
std::vector<int> augment_matching(const BipartiteGraph& graph, Matching& matching,
                                  const std::vector<int>& equations,
                                  const std::vector<bool>* matchable = nullptr);

}  // namespace causeway::structure
