#include "core/instantiate/type_resolver.hpp"

#include <set>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::instantiate {
namespace {

const netlist::ModelDecl* find_netlist_model(const std::string& name, const TypeScope& scope) {
  for (const TypeScope* s = &scope; s; s = s->enclosing) {
    for (const auto& m : s->model->models)
      if (m.name.value == name) return &m;
    if (s->imported)
      for (const auto& file : *s->imported) {
        if (file.name.value == name) return &file;
        for (const auto& m : file.models)
          if (m.name.value == name) return &m;
      }
  }
  return nullptr;
}

std::vector<std::string> visible_uses(const TypeScope& scope) {
  std::vector<std::string> uses;
  for (const TypeScope* s = &scope; s; s = s->enclosing)
    for (const auto& u : s->model->uses) uses.push_back(u.value);
  return uses;
}

}  // namespace

ResolvedType resolve_type(const std::string& name, const SourceLocation& where,
                          const TypeScope& scope) {
  if (const auto* m = find_netlist_model(name, scope)) return {m, ""};
  const auto& registry = model::Registry::global();
  if (registry.find(name)) return {nullptr, name};

  std::set<std::string> candidates;
  for (const std::string& package : visible_uses(scope))
    if (registry.find(package + "." + name)) candidates.insert(package + "." + name);
  if (candidates.size() == 1) return {nullptr, *candidates.begin()};
  if (candidates.size() > 1) {
    std::string list;
    for (const auto& c : candidates) list += (list.empty() ? "" : ", ") + c;
    throw ModelError("type '" + name + "' is ambiguous: it could be " + list +
                         "; write the full name",
                     where);
  }
  // Not under `uses`: name the packages where such a type exists.
  std::vector<std::string> elsewhere = registry.lookup_suffix(name);
  if (!elsewhere.empty()) {
    std::string list;
    for (const auto& c : elsewhere) list += (list.empty() ? "" : ", ") + c;
    throw ModelError("unknown type '" + name + "'; it exists as " + list +
                         " (add its package to `uses` or write the full name)",
                     where);
  }
  std::vector<std::string> all = registry.names();
  std::vector<std::string> short_names;
  for (const auto& full : all) short_names.push_back(full.substr(full.rfind('.') + 1));
  for (const TypeScope* s = &scope; s; s = s->enclosing)
    for (const auto& m : s->model->models) short_names.push_back(m.name.value);
  std::vector<std::string> close = closest_names(name.substr(name.rfind('.') + 1), short_names);
  std::string hint;
  for (const auto& c : close) hint += (hint.empty() ? "" : ", ") + c;
  throw ModelError("unknown type '" + name + "'" + (hint.empty() ? "" : "; did you mean " + hint + "?"),
                   where);
}

}  // namespace causeway::instantiate
