#include "core/pipeline/output_selection.hpp"

#include <unordered_set>

#include "core/common/error.hpp"

namespace causeway::pipeline {

bool glob_match(const std::string& pattern, const std::string& name) {
  // Iterative wildcard matching with backtracking to the last '*'.
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<SelectedOutput> select_outputs(
    const std::vector<std::string>& patterns,
    const std::vector<std::pair<std::string, symbolic::SymbolId>>& available) {
  std::vector<SelectedOutput> selected;
  if (patterns.empty()) {
    for (const auto& [name, symbol] : available) selected.push_back({name, symbol});
    return selected;
  }
  std::unordered_set<std::string> taken;
  for (const std::string& pattern : patterns) {
    bool wildcard = pattern.find('*') != std::string::npos;
    bool any = false;
    for (const auto& [name, symbol] : available) {
      if (wildcard ? !glob_match(pattern, name) : pattern != name) continue;
      any = true;
      if (taken.insert(name).second) selected.push_back({name, symbol});
      if (!wildcard) break;
    }
    if (!any) {
      std::vector<std::string> names;
      for (const auto& entry : available) names.push_back(entry.first);
      std::string hint;
      for (const auto& c : closest_names(pattern, names)) hint += (hint.empty() ? "" : ", ") + c;
      throw ModelError("output '" + pattern + "' matches no variable" +
                       (hint.empty() ? "" : "; did you mean " + hint + "?"));
    }
  }
  return selected;
}

}  // namespace causeway::pipeline
