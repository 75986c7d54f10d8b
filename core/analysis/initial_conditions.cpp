#include "core/analysis/initial_conditions.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/common/error.hpp"
#include "core/structure/augment.hpp"
#include "core/structure/matching.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/print.hpp"
#include "core/symbolic/traversal.hpp"

namespace causeway::analysis {

using symbolic::Expr;
using symbolic::SymbolId;

void add_initial_conditions(WorkingSystem& system,
                            const std::vector<flatten::FlatEquation>& initial_equations,
                            DaeForm& form) {
  symbolic::SymbolMap<Expr> solved;
  for (const auto& a : form.assignments) solved.emplace(a.symbol, a.value);

  // Unknowns of the initial system: every slot's y, then y' of differential slots.
  symbolic::SymbolMap<int> unknown_of;
  std::vector<bool> is_state_unknown;
  for (const Slot& s : form.slots) {
    unknown_of[s.symbol] = static_cast<int>(is_state_unknown.size());
    is_state_unknown.push_back(s.differential);
  }
  for (const Slot& s : form.slots)
    if (s.differential) {
      unknown_of[s.derivative] = static_cast<int>(is_state_unknown.size());
      is_state_unknown.push_back(false);
    }

  std::vector<InitialCondition> conditions;
  for (const auto& eq : initial_equations) {
    Expr residual = replace_derivatives(system, eq.residual());
    conditions.push_back({symbolic::substitute(residual, solved), eq.describe(), false});
  }
  for (const auto& v : system.variables) {
    if (!v.fixed || !v.has_start) continue;
    const Expr* found = solved.find(v.symbol);
    Expr value = found ? *found : Expr::symbol(v.symbol);
    conditions.push_back({value - v.start, v.name + " = " + symbolic::format_number(v.start) +
                                               " (fixed start value)", false});
  }

  auto incidence = [&](const Expr& e) {
    std::vector<int> vars;
    symbolic::for_each_node(e, [&](const Expr& n) {
      if (n.is_symbol())
        if (const int* u = unknown_of.find(n.symbol_id())) vars.push_back(*u);
      return true;
    });
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    return vars;
  };
  structure::BipartiteGraph graph;
  graph.num_variables = static_cast<int>(is_state_unknown.size());
  for (const Residual& r : form.residuals) graph.add_equation(incidence(r.expr));
  std::vector<bool> not_state(graph.num_variables);
  for (int k = 0; k < graph.num_variables; ++k) not_state[k] = !is_state_unknown[k];
  // The DAE's residuals match the derivatives and algebraic unknowns ...
  structure::Matching matching = structure::maximum_matching(graph, &not_state);
  // ... and the initial conditions must take the states.
  std::vector<int> condition_equations;
  for (const auto& c : conditions) condition_equations.push_back(graph.add_equation(incidence(c.residual)));
  matching.equation_to_variable.resize(graph.num_equations, structure::kNone);
  std::vector<int> unmatched = structure::augment_matching(graph, matching, condition_equations);

  if (!unmatched.empty()) {
    std::string list;
    for (int e : unmatched) list += "\n      " + conditions[e - form.residuals.size()].description;
    throw ModelError("the initial system is over-determined: these initial conditions are not "
                     "independent of the others and of the model equations:" + list);
  }

  std::vector<std::string> defaulted;
  for (std::size_t k = 0; k < form.slots.size(); ++k) {
    const Slot& s = form.slots[k];
    int u = unknown_of[s.symbol];
    if (!s.differential || matching.variable_to_equation[u] != structure::kNone) continue;
    conditions.push_back({Expr::symbol(s.symbol) - s.start,
                          s.name + " = " + symbolic::format_number(s.start) + " (start value)", true});
    defaulted.push_back(s.name);
  }
  if (!defaulted.empty()) {
    std::string names;
    for (std::size_t k = 0; k < defaulted.size() && k < 10; ++k) names += (k ? ", " : "") + defaulted[k];
    if (defaulted.size() > 10) names += ", ... (" + std::to_string(defaulted.size() - 10) + " more)";
    form.notes.push_back(std::to_string(defaulted.size()) +
                         " state(s) have no initial condition and start at their start values: " + names);
  }
  form.initial_conditions = std::move(conditions);
}

}  // namespace causeway::analysis
