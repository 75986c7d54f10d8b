#pragma once
// Dulmage–Mendelsohn style diagnosis of a structurally singular system
// (Dulmage & Mendelsohn, "Coverings of bipartite graphs", Canad. J. Math. 1958;
// Pothen & Fan, ACM TOMS 1990, for the alternating-path formulation).
// Given a maximum matching:
//  - over-determined part: everything reachable from an unmatched equation by an
//    alternating path (equation -any edge-> variable -matched edge-> equation);
//  - under-determined part: everything reachable from an unmatched variable by an
//    alternating path (variable -any edge-> equation -matched edge-> variable).
// With a maximum matching the two parts are disjoint, and the equations and
// variables named are exactly the ones a user has to look at.
#include <vector>

#include "core/structure/bipartite_graph.hpp"

namespace causeway::structure {

struct DulmageMendelsohn {
  std::vector<int> overdetermined_equations;  // all sorted ascending
  std::vector<int> overdetermined_variables;
  std::vector<int> underdetermined_equations;
  std::vector<int> underdetermined_variables;
  bool singular() const;
};

// `maximum` must be a maximum matching of `graph` with the same `matchable`
// (variables with matchable[v] == false are known: ignored, never reported).
DulmageMendelsohn dulmage_mendelsohn(const BipartiteGraph& graph, const Matching& maximum,
                                     const std::vector<bool>* matchable = nullptr);

}  // namespace causeway::structure
