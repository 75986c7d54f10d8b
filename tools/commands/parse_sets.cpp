#include <CLI/CLI.hpp>

#include "tools/commands/commands.hpp"

namespace causeway::tools {

std::vector<instantiate::ParameterOverride> parse_sets(const std::vector<std::string>& sets) {
  std::vector<instantiate::ParameterOverride> overrides;
  for (const std::string& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw CLI::ValidationError("--set", "expected NAME=VALUE, got '" + s + "'");
    auto trim = [](std::string t) {
      t.erase(0, t.find_first_not_of(" \t"));
      t.erase(t.find_last_not_of(" \t") + 1);
      return t;
    };
    overrides.push_back({trim(s.substr(0, eq)), trim(s.substr(eq + 1))});
  }
  return overrides;
}

}  // namespace causeway::tools
