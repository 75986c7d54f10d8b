#include "core/model/registry.hpp"

#include "core/common/error.hpp"

namespace causeway::model {

Registry& Registry::global() {
  static Registry instance;
  return instance;
}

void Registry::add(TypeEntry entry) {
  std::string name = entry.name;
  if (entry.type != typeid(void)) names_by_type_.emplace(entry.type, name);
  if (!types_.emplace(name, std::move(entry)).second)
    internal_error("component type registered twice: " + name);
}

const TypeEntry* Registry::find(const std::string& full_name) const {
  auto it = types_.find(full_name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::lookup_suffix(const std::string& name) const {
  std::vector<std::string> found;
  for (const auto& [full, entry] : types_) {
    if (full == name) {
      found.push_back(full);
      continue;
    }
    if (full.size() > name.size() && full.compare(full.size() - name.size(), name.size(), name) == 0 &&
        full[full.size() - name.size() - 1] == '.')
      found.push_back(full);
  }
  return found;
}

const std::string& Registry::name_of(const std::type_index& type) const {
  static const std::string none;
  auto it = names_by_type_.find(type);
  return it == names_by_type_.end() ? none : it->second;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> all;
  for (const auto& [full, entry] : types_) all.push_back(full);
  return all;
}

std::unique_ptr<Component> Registry::create(const std::string& full_name) const {
  const TypeEntry* entry = find(full_name);
  if (!entry) internal_error("create: unknown type " + full_name);
  auto component = entry->make();
  component->set_type_name(full_name);
  if (component->description().empty()) component->set_description(entry->description);
  return component;
}

}  // namespace causeway::model
