#include "core/structure/augment.hpp"

namespace causeway::structure {

std::vector<int> augment_matching(const BipartiteGraph& graph, Matching& matching,
                                  const std::vector<int>& equations,
                                  const std::vector<bool>* matchable) {
  auto allowed = [&](int v) { return !matchable || (*matchable)[v]; };
  std::vector<int> failed;
  std::vector<int> visited(graph.num_variables, -1);  // stamp: search number
  int search = 0;
  for (int start : equations) {
    if (matching.equation_to_variable[start] != kNone) continue;
    // Cheap pass: a free variable right there.
    bool done = false;
    for (int v : graph.equation_variables[start]) {
      if (allowed(v) && matching.variable_to_equation[v] == kNone) {
        matching.equation_to_variable[start] = v;
        matching.variable_to_equation[v] = start;
        done = true;
        break;
      }
    }
    if (done) continue;
    // Depth-first search for an augmenting path, with an explicit stack of
    // (equation, next incidence position) and the variable used to reach it.
    ++search;
    std::vector<std::pair<int, std::size_t>> stack{{start, 0}};
    std::vector<int> via;  // via[k]: variable that led to stack[k+1]
    int free_variable = kNone;
    while (!stack.empty() && free_variable == kNone) {
      auto& [e, next] = stack.back();
      const auto& vars = graph.equation_variables[e];
      if (next >= vars.size()) {
        stack.pop_back();
        if (!via.empty()) via.pop_back();
        continue;
      }
      int v = vars[next++];
      if (!allowed(v) || visited[v] == search) continue;
      visited[v] = search;
      int owner = matching.variable_to_equation[v];
      if (owner == kNone) {
        free_variable = v;
        via.push_back(v);
        break;
      }
      via.push_back(v);
      stack.emplace_back(owner, 0);
    }
    if (free_variable == kNone) {
      failed.push_back(start);
      continue;
    }
    // Flip the path: stack[k] takes via[k].
    for (std::size_t k = 0; k < stack.size(); ++k) {
      int e = stack[k].first;
      int v = via[k];
      matching.equation_to_variable[e] = v;
      matching.variable_to_equation[v] = e;
    }
  }
  return failed;
}

}  // namespace causeway::structure
