#pragma once
// Hierarchical names built from a parent's: "cell[3]" + "R1" = "cell[3].R1",
// as Component::path() spells them, without walking up to the root each time.
#include <string>

namespace causeway::model {

inline std::string join_path(const std::string& prefix, const std::string& name) {
  if (prefix.empty()) return name;
  if (name.empty()) return prefix;
  std::string path;  // one allocation, not one per +
  path.reserve(prefix.size() + 1 + name.size());
  path += prefix;
  path += '.';
  path += name;
  return path;
}

}  // namespace causeway::model
