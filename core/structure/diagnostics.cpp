#include "core/structure/diagnostics.hpp"

#include <algorithm>
#include <vector>

#include "core/common/error.hpp"

namespace causeway::structure {

bool DulmageMendelsohn::singular() const {
  return !overdetermined_equations.empty() || !overdetermined_variables.empty() ||
         !underdetermined_equations.empty() || !underdetermined_variables.empty();
}

namespace {

// Breadth-first search over alternating paths. `adjacency` maps a start-side
// node to its neighbours on the other side; `matched_partner` maps an other-side
// node back to the start side along the matching.
void alternating_reach(const std::vector<int>& starts,
                       const std::vector<std::vector<int>>& adjacency,
                       const std::vector<int>& matched_partner,
                       const std::vector<bool>& other_side_usable, std::vector<int>& start_side,
                       std::vector<int>& other_side) {
  std::vector<bool> seen_start(adjacency.size(), false);
  std::vector<bool> seen_other(matched_partner.size(), false);
  std::vector<int> queue;
  for (int s : starts) {
    seen_start[s] = true;
    queue.push_back(s);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    int node = queue[head];
    start_side.push_back(node);
    for (int neighbour : adjacency[node]) {
      if (!other_side_usable[neighbour] || seen_other[neighbour]) continue;
      seen_other[neighbour] = true;
      other_side.push_back(neighbour);
      int partner = matched_partner[neighbour];
      if (partner != kNone && !seen_start[partner]) {
        seen_start[partner] = true;
        queue.push_back(partner);
      }
    }
  }
  std::sort(start_side.begin(), start_side.end());
  std::sort(other_side.begin(), other_side.end());
}

}  // namespace

DulmageMendelsohn dulmage_mendelsohn(const BipartiteGraph& graph, const Matching& maximum,
                                     const std::vector<bool>* matchable) {
  if (static_cast<int>(maximum.equation_to_variable.size()) != graph.num_equations ||
      static_cast<int>(maximum.variable_to_equation.size()) != graph.num_variables) {
    internal_error("dulmage_mendelsohn: matching does not fit the graph");
  }
  std::vector<bool> variable_usable =
      matchable ? *matchable : std::vector<bool>(graph.num_variables, true);
  std::vector<bool> every_equation(graph.num_equations, true);

  std::vector<int> free_equations;
  for (int e = 0; e < graph.num_equations; ++e) {
    if (maximum.equation_to_variable[e] == kNone) free_equations.push_back(e);
  }
  std::vector<int> free_variables;
  for (int v = 0; v < graph.num_variables; ++v) {
    if (variable_usable[v] && maximum.variable_to_equation[v] == kNone) free_variables.push_back(v);
  }

  // Nothing is reached from no start: a perfect matching (the common case)
  // skips the searches, and the transpose of a graph of 1e5 equations.
  DulmageMendelsohn result;
  if (!free_equations.empty())
    alternating_reach(free_equations, graph.equation_variables, maximum.variable_to_equation,
                      variable_usable, result.overdetermined_equations,
                      result.overdetermined_variables);
  if (!free_variables.empty())
    alternating_reach(free_variables, graph.variable_equations(), maximum.equation_to_variable,
                      every_equation, result.underdetermined_variables,
                      result.underdetermined_equations);
  return result;
}

}  // namespace causeway::structure
