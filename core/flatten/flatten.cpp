#include "core/flatten/flatten.hpp"

#include <unordered_map>

#include "core/common/error.hpp"
#include "core/flatten/connection_sets.hpp"
#include "core/flatten/parameter_values.hpp"

namespace causeway::flatten {
namespace {

void collect(model::Component& c, FlatSystem& flat) {
  std::vector<model::Component*> stack{&c};
  while (!stack.empty()) {
    model::Component* x = stack.back();
    stack.pop_back();
    const std::string path = x->path();
    for (const auto& p : x->parameters())
      flat.parameters.push_back({p->symbol, symbolic::symbol_name(p->symbol), p->unit,
                                 p->description, p->binding, 0.0, p->where});
    for (const auto& v : x->variables())
      flat.variables.push_back({v->symbol, symbolic::symbol_name(v->symbol), v->unit, v->start,
                                v->fixed, v->nominal, v->state_select, path, v->where,
                                v->variability == model::Variability::Discrete, v->kind});
    if (!x->is_connector()) {
      model::Equations eq;
      x->collect_equations(eq);
      for (auto& e : eq.list())
        flat.equations.push_back({e.lhs, e.rhs, e.origin, e.where.known() ? e.where : x->where(), e.text});
      for (auto& w : eq.whens()) {
        if (!w.where.known()) w.where = x->where();
        flat.whens.push_back(std::move(w));
      }
      for (const auto& e : x->initial_equations())
        flat.initial_equations.push_back({e.lhs, e.rhs, path, e.where, e.text});
      for (const auto& e : eq.initial())
        flat.initial_equations.push_back({e.lhs, e.rhs, path, e.where.known() ? e.where : x->where(), e.text});
    }
    // Children in declaration order (the stack reverses them).
    for (auto it = x->children().rbegin(); it != x->children().rend(); ++it)
      stack.push_back(it->get());
  }
}

}  // namespace

FlatSystem flatten(model::Component& root, const std::string& model_name) {
  root.assign_names("");
  FlatSystem flat;
  flat.model_name = model_name;
  collect(root, flat);
  connection_equations(root, flat.equations);
  evaluate_parameters(flat.parameters);
  return flat;
}

}  // namespace causeway::flatten
