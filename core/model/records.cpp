#include "core/model/records.hpp"

#include "core/common/error.hpp"

namespace causeway::model {

RecordRegistry& RecordRegistry::global() {
  static RecordRegistry instance;
  return instance;
}

void RecordRegistry::add(RecordEntry entry) {
  std::string name = entry.name;
  if (!records_.emplace(name, std::move(entry)).second)
    internal_error("record registered twice: " + name);
}

const RecordEntry* RecordRegistry::find(const std::string& full_name) const {
  auto it = records_.find(full_name);
  return it == records_.end() ? nullptr : &it->second;
}

std::vector<std::string> RecordRegistry::lookup_suffix(const std::string& name) const {
  std::vector<std::string> found;
  for (const auto& [full, entry] : records_) {
    if (full == name ||
        (full.size() > name.size() && full.compare(full.size() - name.size(), name.size(), name) == 0 &&
         full[full.size() - name.size() - 1] == '.'))
      found.push_back(full);
  }
  return found;
}

std::vector<std::string> RecordRegistry::names() const {
  std::vector<std::string> all;
  for (const auto& [full, entry] : records_) all.push_back(full);
  return all;
}

}  // namespace causeway::model
