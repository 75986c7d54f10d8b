#pragma once
// The mutable system the analysis passes share: variables by index (with
// derivative links) and equations as residual expressions.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/flatten/flat_system.hpp"
#include "core/model/variable.hpp"
#include "core/symbolic/expr.hpp"

namespace causeway::analysis {

struct WorkVariable {
  symbolic::SymbolId symbol = 0;
  std::string name;
  double start = 0.0;
  bool has_start = false;
  bool fixed = false;
  double nominal = 1.0;
  model::StateSelect state_select = model::StateSelect::Default;
  std::string component;
  SourceLocation where;
  int derivative = -1;  // index of der(this), -1 if none
  int integral = -1;    // index of the variable this is the derivative of
};

struct WorkEquation {
  symbolic::Expr residual;
  std::string description;
  SourceLocation where;
};

struct WorkingSystem {
  std::vector<WorkVariable> variables;
  std::vector<WorkEquation> equations;
  std::unordered_map<symbolic::SymbolId, int> index;  // variable symbol → index
  std::unordered_map<symbolic::SymbolId, double> parameter_values;

  int find(symbolic::SymbolId s) const {
    auto it = index.find(s);
    return it == index.end() ? -1 : it->second;
  }
  // The derivative variable of `v`, created ("der(name)") when missing.
  int derivative_of(int v);
  // Variable indices occurring in an expression.
  std::vector<int> incidence(const symbolic::Expr& e) const;
  double value_of_parameters(const symbolic::Expr& e) const;
};

// Builds the working system from the simplified flat system: starts
// evaluated, der(x) replaced by derivative variables (der(expr) expanded).
WorkingSystem make_working_system(const flatten::FlatSystem& system);

// Replaces der() in an expression of `system` by derivative variables.
symbolic::Expr replace_derivatives(WorkingSystem& system, const symbolic::Expr& e);

}  // namespace causeway::analysis
