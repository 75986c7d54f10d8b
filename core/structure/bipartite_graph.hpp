#pragma once
// The structural layer works on integers only (STYLE.md lesson 4): equations
// 0..E-1, variables 0..V-1, and which variables occur in which equation.
// Expressions never reach this folder.
#include <string>
#include <vector>

namespace causeway::structure {

inline constexpr int kNone = -1;

struct BipartiteGraph {
  int num_equations = 0;
  int num_variables = 0;
  std::vector<std::vector<int>> equation_variables;  // per equation, sorted, unique

  // Adds an equation with the given incidence; returns its index.
  int add_equation(std::vector<int> variables);
  int add_variable();
  // The transpose: per variable, the equations it occurs in.
  std::vector<std::vector<int>> variable_equations() const;
};

// A matching: equation_to_variable[e] / variable_to_equation[v], kNone if unmatched.
struct Matching {
  std::vector<int> equation_to_variable;
  std::vector<int> variable_to_equation;
  int size() const;
};

// Printable incidence matrix with the matching marked, for `check --verbose`.
std::string incidence_string(const BipartiteGraph& graph, const Matching* matching = nullptr);

// "3, 5, 8": indices for error messages.
std::string index_list(const std::vector<int>& indices);

}  // namespace causeway::structure
