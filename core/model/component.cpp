#include "core/model/component.hpp"

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::model {
namespace {
std::string join(const std::string& prefix, const std::string& name) {
  if (prefix.empty()) return name;
  if (name.empty()) return prefix;
  return prefix + "." + name;
}
}  // namespace

std::string Component::path() const {
  if (!parent_) return "";
  return join(parent_->path(), name_);
}

Parameter* Component::find_parameter(const std::string& name) {
  for (auto& p : parameters_)
    if (p->name == name) return p.get();
  return nullptr;
}

Variable* Component::find_variable(const std::string& name) {
  for (auto& v : variables_)
    if (v->name == name) return v.get();
  return nullptr;
}

Component* Component::find_child(const std::string& name) {
  auto it = child_index_.find(name);
  return it == child_index_.end() ? nullptr : it->second;
}

void Component::expose_connector(const std::string& name, Component& inner) {
  if (find_parameter(name) || find_variable(name) || find_child(name))
    throw ModelError("'" + name + "' is declared twice", {}, path());
  exposed_.emplace_back(name, &inner);
  child_index_.emplace(name, &inner);
}

std::vector<std::string> Component::member_names() const {
  std::vector<std::string> names;
  for (const auto& p : parameters_) names.push_back(p->name);
  for (const auto& v : variables_)
    if (!v->name.empty()) names.push_back(v->name);
  for (const auto& c : children_) names.push_back(c->name_);
  for (const auto& [exposed, inner] : exposed_) names.push_back(exposed);
  return names;
}

Parameter& Component::add_parameter(const std::string& name, const std::string& unit,
                                    Expr binding, const std::string& description) {
  if (find_parameter(name) || find_variable(name) || find_child(name))
    throw ModelError("'" + name + "' is declared twice", {}, path());
  auto p = std::make_unique<Parameter>();
  p->name = name;
  p->symbol = symbolic::new_symbol(name);
  p->unit = unit;
  p->description = description;
  p->binding = binding;
  p->owner = this;
  parameters_.push_back(std::move(p));
  return *parameters_.back();
}

Variable& Component::add_variable(const std::string& name, const std::string& unit,
                                  const VariableOptions& options) {
  if ((!name.empty() && (find_parameter(name) || find_variable(name) || find_child(name))))
    throw ModelError("'" + name + "' is declared twice", {}, path());
  auto v = std::make_unique<Variable>();
  v->name = name;
  v->symbol = symbolic::new_symbol(name);
  v->unit = unit;
  v->description = options.description;
  if (options.start) v->start = Expr(*options.start);
  v->fixed = options.fixed;
  v->nominal = options.nominal;
  v->state_select = options.state_select;
  v->owner = this;
  variables_.push_back(std::move(v));
  return *variables_.back();
}

Component& Component::add_child(const std::string& name, std::unique_ptr<Component> child) {
  if (find_parameter(name) || find_variable(name) || find_child(name))
    throw ModelError("'" + name + "' is declared twice", {}, path());
  child->name_ = name;
  child->parent_ = this;
  if (child->type_name_.empty()) child->type_name_ = Registry::global().name_of(typeid(*child));
  child_index_.emplace(name, child.get());
  children_.push_back(std::move(child));
  return *children_.back();
}

void Component::collect_equations(Equations& eq) const {
  std::size_t first = eq.list().size();
  equations(eq);
  std::string origin = path();
  for (std::size_t k = first; k < eq.list().size(); ++k)
    if (eq.list()[k].origin.empty()) eq.list()[k].origin = origin;
  for (const Equation& e : extra_equations_) eq.add(e);
  for (auto& w : eq.whens())
    if (w.origin.empty()) w.origin = origin;
  for (const WhenClause& w : extra_whens_) eq.add_when(w);
}

void Component::assign_names(const std::string& prefix) {
  for (auto& p : parameters_) symbolic::rename_symbol(p->symbol, join(prefix, p->name));
  for (auto& v : variables_) symbolic::rename_symbol(v->symbol, join(prefix, v->name));
  for (auto& c : children_) c->assign_names(join(prefix, c->name_));
}

Expr Component::parameter(const std::string& name, const std::string& unit, double default_value,
                          const std::string& description) {
  return add_parameter(name, unit, Expr(default_value), description).expr();
}

Expr Component::integer_parameter(const std::string& name, long default_value,
                                  const std::string& description) {
  Parameter& p = add_parameter(name, "", Expr(static_cast<double>(default_value)), description);
  p.is_integer = true;
  return p.expr();
}

Expr Component::boolean_parameter(const std::string& name, bool default_value,
                                  const std::string& description) {
  Parameter& p = add_parameter(name, "", Expr(default_value ? 1.0 : 0.0), description);
  p.is_boolean = true;
  return p.expr();
}

Expr Component::variable(const std::string& name, const std::string& unit,
                         const VariableOptions& options) {
  return add_variable(name, unit, options).expr();
}

Expr Component::boolean_variable(const std::string& name, const VariableOptions& options) {
  Variable& v = add_variable(name, "", options);
  v.variability = Variability::Discrete;
  v.kind = ValueKind::Boolean;
  return v.expr();
}

Expr Component::integer_variable(const std::string& name, const VariableOptions& options) {
  Variable& v = add_variable(name, "", options);
  v.variability = Variability::Discrete;
  v.kind = ValueKind::Integer;
  return v.expr();
}

Expr Component::discrete_variable(const std::string& name, const std::string& unit,
                                  const VariableOptions& options) {
  Variable& v = add_variable(name, unit, options);
  v.variability = Variability::Discrete;
  return v.expr();
}

Expr Component::potential(const std::string& name, const std::string& unit) {
  Variable& v = add_variable(name, unit);
  v.role = ConnectorRole::Potential;
  return v.expr();
}

Expr Component::flow(const std::string& name, const std::string& unit) {
  Variable& v = add_variable(name, unit);
  v.role = ConnectorRole::Flow;
  return v.expr();
}

Expr Component::signal(ConnectorRole role, const std::string& unit, ValueKind kind) {
  Variable& v = add_variable("", unit);
  v.role = role;
  v.kind = kind;
  // Boolean and Integer signals change only at events.
  if (kind != ValueKind::Real) v.variability = Variability::Discrete;
  return v.expr();
}

}  // namespace causeway::model
