#include "core/structure/pantelides.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/structure/diagnostics.hpp"
#include "core/structure/matching.hpp"

namespace causeway::structure {

namespace {

// Fills the integral and order maps of `reduction` from its derivative map,
// rejecting maps that are not disjoint chains x -> der(x) -> der(der(x)) ...
void derive_variable_maps(IndexReduction& reduction) {
  const int n = reduction.graph.num_variables;
  auto& derivative = reduction.variable_derivative;
  if (derivative.empty()) derivative.assign(n, kNone);
  if (static_cast<int>(derivative.size()) != n) {
    internal_error("pantelides: variable_derivative must have one entry per variable");
  }
  reduction.variable_integral.assign(n, kNone);
  for (int v = 0; v < n; ++v) {
    int d = derivative[v];
    if (d == kNone) continue;
    if (d < 0 || d >= n || d == v || reduction.variable_integral[d] != kNone) {
      internal_error("pantelides: variable_derivative is not a set of derivative chains");
    }
    reduction.variable_integral[d] = v;
  }
  reduction.variable_order.assign(n, -1);
  for (int v = 0; v < n; ++v) {
    if (reduction.variable_integral[v] != kNone) continue;
    int order = 0;
    for (int u = v; u != kNone; u = derivative[u]) reduction.variable_order[u] = order++;
  }
  if (std::count(reduction.variable_order.begin(), reduction.variable_order.end(), -1) > 0) {
    internal_error("pantelides: variable_derivative contains a cycle");
  }
}

// Matches equations to variable families, each family represented by its
// undifferentiated variable; throws StructuralError when that is impossible.
void require_structurally_nonsingular(const IndexReduction& reduction) {
  const BipartiteGraph& graph = reduction.graph;
  BipartiteGraph families;
  families.num_variables = graph.num_variables;
  std::vector<bool> is_family(graph.num_variables);
  for (int v = 0; v < graph.num_variables; ++v) {
    is_family[v] = reduction.variable_integral[v] == kNone;
  }
  for (int e = 0; e < graph.num_equations; ++e) {
    std::vector<int> incidence;
    incidence.reserve(graph.equation_variables[e].size());
    for (int v : graph.equation_variables[e]) {
      int base = v;
      while (reduction.variable_integral[base] != kNone) base = reduction.variable_integral[base];
      incidence.push_back(base);
    }
    families.add_equation(std::move(incidence));
  }
  Matching matching = maximum_matching(families, &is_family);
  DulmageMendelsohn diagnosis = dulmage_mendelsohn(families, matching, &is_family);
  if (!diagnosis.singular()) return;
  std::string message = "the system is structurally singular";
  if (!diagnosis.overdetermined_equations.empty()) {
    message += "; over-determined: equations {" + index_list(diagnosis.overdetermined_equations) +
               "} for variables {" + index_list(diagnosis.overdetermined_variables) + "}";
  }
  if (!diagnosis.underdetermined_variables.empty()) {
    message += "; under-determined: variables {" + index_list(diagnosis.underdetermined_variables) +
               "} with equations {" + index_list(diagnosis.underdetermined_equations) + "}";
  }
  throw StructuralError(message, std::move(diagnosis));
}

class Pantelides {
 public:
  explicit Pantelides(IndexReduction& reduction) : r_(reduction) {}

  void run() {
    BipartiteGraph& graph = r_.graph;
    r_.equation_derivative.assign(graph.num_equations, kNone);
    r_.equation_integral.assign(graph.num_equations, kNone);
    r_.equation_order.assign(graph.num_equations, 0);
    equation_color_.assign(graph.num_equations, 0);
    variable_color_.assign(graph.num_variables, 0);
    // A maximum matching first makes index-1 systems near-linear; Pantelides'
    // invariant (processed equations are matched) holds for any matched set.
    std::vector<bool> highest(graph.num_variables);
    for (int v = 0; v < graph.num_variables; ++v) highest[v] = is_highest(v);
    Matching initial = maximum_matching(graph, &highest);
    assignment_ = initial.variable_to_equation;

    // Pryce's offsets are bounded by the number of unknowns plus the derivative
    // orders present; exceeding it means the precondition check is broken.
    const int order_limit = graph.num_equations + graph.num_variables + 1;
    for (int k = 0; k < r_.num_input_equations; ++k) {
      if (initial.equation_to_variable[k] != kNone) continue;
      int equation = k;
      while (!augmenting_path(equation)) {
        differentiate_colored();
        equation = r_.equation_derivative[equation];
        if (r_.equation_order[equation] > order_limit) {
          internal_error("pantelides: differentiation does not terminate");
        }
      }
    }
    finish();
  }

 private:
  bool is_highest(int v) const { return r_.variable_derivative[v] == kNone; }

  // Iterative depth-first search for an augmenting path from `root` through
  // highest-derivative variables. On failure the visited ("colored") equations
  // and variables are left in colored_equations_ / colored_variables_.
  bool augmenting_path(int root) {
    ++color_;
    colored_equations_.assign(1, root);
    colored_variables_.clear();
    equation_color_[root] = color_;
    std::vector<int> path_equations{root};
    std::vector<int> next_edge{-1};   // -1: free variables not yet looked for
    std::vector<int> path_variables;  // path_variables[k] leads from path_equations[k]
    while (!path_equations.empty()) {
      int e = path_equations.back();
      const auto& variables = r_.graph.equation_variables[e];
      if (next_edge.back() < 0) {
        next_edge.back() = 0;
        for (int v : variables) {
          if (is_highest(v) && assignment_[v] == kNone) {
            assignment_[v] = e;
            for (int k = static_cast<int>(path_variables.size()) - 1; k >= 0; --k) {
              assignment_[path_variables[k]] = path_equations[k];
            }
            return true;
          }
        }
      }
      bool descended = false;
      while (next_edge.back() < static_cast<int>(variables.size())) {
        int v = variables[next_edge.back()++];
        if (!is_highest(v) || variable_color_[v] == color_) continue;
        variable_color_[v] = color_;
        colored_variables_.push_back(v);
        int next = assignment_[v];
        if (equation_color_[next] == color_) continue;
        equation_color_[next] = color_;
        colored_equations_.push_back(next);
        path_variables.push_back(v);
        path_equations.push_back(next);
        next_edge.push_back(-1);
        descended = true;
        break;
      }
      if (!descended) {
        path_equations.pop_back();
        next_edge.pop_back();
        if (!path_variables.empty()) path_variables.pop_back();
      }
    }
    return false;
  }

  int add_derivative_variable(int v) {
    int d = r_.graph.add_variable();
    r_.variable_derivative[v] = d;
    r_.variable_derivative.push_back(kNone);
    r_.variable_integral.push_back(v);
    r_.variable_order.push_back(r_.variable_order[v] + 1);
    assignment_.push_back(kNone);
    variable_color_.push_back(0);
    return d;
  }

  void differentiate_colored() {
    for (int v : colored_variables_) add_derivative_variable(v);
    for (int e : colored_equations_) {
      std::vector<int> incidence = r_.graph.equation_variables[e];
      for (int v : r_.graph.equation_variables[e]) {
        if (is_highest(v)) internal_error("pantelides: colored equation has an uncolored variable");
        incidence.push_back(r_.variable_derivative[v]);
      }
      int d = r_.graph.add_equation(std::move(incidence));
      r_.equation_derivative[e] = d;
      r_.equation_derivative.push_back(kNone);
      r_.equation_integral.push_back(e);
      r_.equation_order.push_back(r_.equation_order[e] + 1);
      equation_color_.push_back(0);
      ++r_.differentiated_equations;
    }
    // The differentiated equations inherit the assignment one level up.
    for (int v : colored_variables_) {
      assignment_[r_.variable_derivative[v]] = r_.equation_derivative[assignment_[v]];
      assignment_[v] = kNone;
    }
  }

  void finish() {
    const BipartiteGraph& graph = r_.graph;
    r_.matching.variable_to_equation = assignment_;
    r_.matching.equation_to_variable.assign(graph.num_equations, kNone);
    for (int v = 0; v < graph.num_variables; ++v) {
      if (assignment_[v] != kNone) r_.matching.equation_to_variable[assignment_[v]] = v;
    }
    int max_order = 0;
    for (int order : r_.equation_order) max_order = std::max(max_order, order);
    bool has_algebraic = false;
    for (int v = 0; v < graph.num_variables; ++v) {
      has_algebraic |= is_highest(v) && r_.variable_integral[v] == kNone;
    }
    r_.index = max_order + (has_algebraic ? 1 : 0);
  }

  IndexReduction& r_;
  std::vector<int> assignment_;  // variable -> equation
  std::vector<int> equation_color_;
  std::vector<int> variable_color_;
  int color_ = 0;
  std::vector<int> colored_equations_;
  std::vector<int> colored_variables_;
};

}  // namespace

IndexReduction pantelides(const BipartiteGraph& graph, std::vector<int> variable_derivative) {
  IndexReduction reduction;
  reduction.graph = graph;
  reduction.variable_derivative = std::move(variable_derivative);
  reduction.num_input_equations = graph.num_equations;
  reduction.num_input_variables = graph.num_variables;
  derive_variable_maps(reduction);
  require_structurally_nonsingular(reduction);
  Pantelides(reduction).run();
  return reduction;
}

}  // namespace causeway::structure
