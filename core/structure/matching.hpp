#pragma once
// Maximum bipartite matching of equations to variables (Hopcroft & Karp, "An
// n^{5/2} algorithm for maximum matchings in bipartite graphs", SIAM J. Comput.
// 1973), after a greedy initial matching. The depth-first phase uses an explicit
// stack: chains of 1e5 equations must not overflow the call stack.
#include <vector>

#include "core/structure/bipartite_graph.hpp"

namespace causeway::structure {

// Variables with matchable[v] == false are treated as known: they are never
// matched. The result is sized to the graph (all equations and variables).
Matching maximum_matching(const BipartiteGraph& graph,
                          const std::vector<bool>* matchable = nullptr);

}  // namespace causeway::structure
