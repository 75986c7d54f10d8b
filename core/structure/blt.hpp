#pragma once
// Block lower triangular ordering: Tarjan's strongly connected components
// (R. Tarjan, "Depth-first search and linear graph algorithms", SIAM J. Comput.
// 1(2), 1972) of the dependency graph the matching induces — equation e depends
// on equation e' when e uses an unknown variable matched to e'. Iterative, with
// an explicit stack: chains of 1e5 equations occur (RC ladder benchmark).
#include <vector>

#include "core/structure/bipartite_graph.hpp"

namespace causeway::structure {

// One block: equations[k] is matched to variables[k]; equations sorted ascending.
// A block of size one is an explicit assignment, larger blocks are algebraic loops.
struct Block {
  std::vector<int> equations;
  std::vector<int> variables;
};

// Blocks in solvable order: each block's equations reference only variables of
// the same or earlier blocks and variables with unknown[v] == false.
// Only matched equations are ordered; every unknown variable an ordered equation
// references must be matched (internal error otherwise).
std::vector<Block> blt_sort(const BipartiteGraph& graph, const Matching& matching,
                            const std::vector<bool>& unknown);

}  // namespace causeway::structure
