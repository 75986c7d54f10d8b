#include "core/structure/matching.hpp"

#include <limits>
#include <vector>

namespace causeway::structure {

namespace {

constexpr int kUnreached = std::numeric_limits<int>::max();

class HopcroftKarp {
 public:
  HopcroftKarp(const BipartiteGraph& graph, const std::vector<bool>* matchable)
      : graph_(graph), matchable_(matchable) {
    matching_.equation_to_variable.assign(graph.num_equations, kNone);
    matching_.variable_to_equation.assign(graph.num_variables, kNone);
  }

  Matching run() {
    match_greedily();
    while (build_layers()) {
      next_edge_.assign(graph_.num_equations, 0);
      for (int e = 0; e < graph_.num_equations; ++e) {
        if (matching_.equation_to_variable[e] == kNone) augment_from(e);
      }
    }
    return std::move(matching_);
  }

 private:
  bool usable(int v) const { return matchable_ == nullptr || (*matchable_)[v]; }

  void match_greedily() {
    for (int e = 0; e < graph_.num_equations; ++e) {
      for (int v : graph_.equation_variables[e]) {
        if (usable(v) && matching_.variable_to_equation[v] == kNone) {
          pair(e, v);
          break;
        }
      }
    }
  }

  // Breadth-first layering from the free equations along alternating paths.
  // Returns whether some free variable is reachable (an augmenting path exists).
  bool build_layers() {
    layer_.assign(graph_.num_equations, kUnreached);
    std::vector<int> queue;
    for (int e = 0; e < graph_.num_equations; ++e) {
      if (matching_.equation_to_variable[e] == kNone) {
        layer_[e] = 0;
        queue.push_back(e);
      }
    }
    bool reached_free_variable = false;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      int e = queue[head];
      for (int v : graph_.equation_variables[e]) {
        if (!usable(v)) continue;
        int next = matching_.variable_to_equation[v];
        if (next == kNone) {
          reached_free_variable = true;
        } else if (layer_[next] == kUnreached) {
          layer_[next] = layer_[e] + 1;
          queue.push_back(next);
        }
      }
    }
    return reached_free_variable;
  }

  // Iterative depth-first search along the layers; flips the path if it ends
  // at a free variable. Dead ends are removed from the layering.
  void augment_from(int root) {
    path_equations_.assign(1, root);
    path_variables_.clear();  // path_variables_[k] leads from path_equations_[k] to [k+1]
    while (!path_equations_.empty()) {
      int e = path_equations_.back();
      const auto& variables = graph_.equation_variables[e];
      if (next_edge_[e] == static_cast<int>(variables.size())) {
        layer_[e] = kUnreached;
        path_equations_.pop_back();
        if (!path_variables_.empty()) path_variables_.pop_back();
        continue;
      }
      int v = variables[next_edge_[e]++];
      if (!usable(v)) continue;
      int next = matching_.variable_to_equation[v];
      if (next == kNone) {
        path_variables_.push_back(v);
        for (std::size_t k = 0; k < path_equations_.size(); ++k) {
          pair(path_equations_[k], path_variables_[k]);
        }
        return;
      }
      if (layer_[next] == layer_[e] + 1) {
        path_variables_.push_back(v);
        path_equations_.push_back(next);
      }
    }
  }

  void pair(int e, int v) {
    matching_.equation_to_variable[e] = v;
    matching_.variable_to_equation[v] = e;
  }

  const BipartiteGraph& graph_;
  const std::vector<bool>* matchable_;
  Matching matching_;
  std::vector<int> layer_;
  std::vector<int> next_edge_;
  std::vector<int> path_equations_;
  std::vector<int> path_variables_;
};

}  // namespace

Matching maximum_matching(const BipartiteGraph& graph, const std::vector<bool>* matchable) {
  return HopcroftKarp(graph, matchable).run();
}

}  // namespace causeway::structure
