#include "core/structure/blt.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/common/error.hpp"

namespace causeway::structure {

namespace {

class Tarjan {
 public:
  Tarjan(const BipartiteGraph& graph, const Matching& matching, const std::vector<bool>& unknown)
      : graph_(graph), matching_(matching), unknown_(unknown) {}

  std::vector<Block> run() {
    const int n = graph_.num_equations;
    visit_index_.assign(n, kNone);
    low_link_.assign(n, 0);
    on_stack_.assign(n, false);
    for (int e = 0; e < n; ++e) {
      if (matching_.equation_to_variable[e] != kNone && visit_index_[e] == kNone) visit_from(e);
    }
    return std::move(blocks_);
  }

 private:
  // The equation that `e`'s k-th variable makes it depend on, or kNone.
  int dependency(int e, int k) const {
    int v = graph_.equation_variables[e][k];
    if (!unknown_[v]) return kNone;
    int producer = matching_.variable_to_equation[v];
    if (producer == kNone) internal_error("blt_sort: an unknown variable is not matched");
    return producer == e ? kNone : producer;
  }

  void discover(int e) {
    visit_index_[e] = low_link_[e] = counter_++;
    component_stack_.push_back(e);
    on_stack_[e] = true;
    call_stack_.emplace_back(e, 0);
  }

  void visit_from(int root) {
    discover(root);
    while (!call_stack_.empty()) {
      auto& [e, next_edge] = call_stack_.back();
      const int degree = static_cast<int>(graph_.equation_variables[e].size());
      if (next_edge < degree) {
        int w = dependency(e, next_edge++);
        if (w == kNone) continue;
        if (visit_index_[w] == kNone) {
          discover(w);  // invalidates e and next_edge
        } else if (on_stack_[w]) {
          low_link_[e] = std::min(low_link_[e], visit_index_[w]);
        }
        continue;
      }
      int finished = e;
      call_stack_.pop_back();
      if (low_link_[finished] == visit_index_[finished]) emit_component(finished);
      if (!call_stack_.empty()) {
        int parent = call_stack_.back().first;
        low_link_[parent] = std::min(low_link_[parent], low_link_[finished]);
      }
    }
  }

  // Dependencies finish first in Tarjan's algorithm, so components come out
  // already in solvable order.
  void emit_component(int root) {
    Block block;
    int e;
    do {
      e = component_stack_.back();
      component_stack_.pop_back();
      on_stack_[e] = false;
      block.equations.push_back(e);
    } while (e != root);
    std::sort(block.equations.begin(), block.equations.end());
    for (int eq : block.equations) block.variables.push_back(matching_.equation_to_variable[eq]);
    blocks_.push_back(std::move(block));
  }

  const BipartiteGraph& graph_;
  const Matching& matching_;
  const std::vector<bool>& unknown_;
  std::vector<int> visit_index_;
  std::vector<int> low_link_;
  std::vector<bool> on_stack_;
  std::vector<int> component_stack_;
  std::vector<std::pair<int, int>> call_stack_;  // (equation, next variable position)
  int counter_ = 0;
  std::vector<Block> blocks_;
};

}  // namespace

std::vector<Block> blt_sort(const BipartiteGraph& graph, const Matching& matching,
                            const std::vector<bool>& unknown) {
  if (static_cast<int>(matching.equation_to_variable.size()) != graph.num_equations ||
      static_cast<int>(matching.variable_to_equation.size()) != graph.num_variables ||
      static_cast<int>(unknown.size()) != graph.num_variables) {
    internal_error("blt_sort: matching or unknown mask does not fit the graph");
  }
  return Tarjan(graph, matching, unknown).run();
}

}  // namespace causeway::structure
