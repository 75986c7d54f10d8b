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

std::vector<SelectedOutput> select_outputs(const std::vector<std::string>& patterns,
                                           const NamedSymbols& available,
                                           const NamedSymbols& parameters) {
  std::vector<SelectedOutput> selected;
  if (patterns.empty()) {
    for (const auto& [name, symbol] : available) selected.push_back({name, symbol});
    return selected;
  }
  std::unordered_set<std::string> taken;
  auto take = [&](const std::string& name, symbolic::SymbolId symbol) {
    if (taken.insert(name).second) selected.push_back({name, symbol});
  };
  for (const std::string& pattern : patterns) {
    bool wildcard = pattern.find('*') != std::string::npos;
    bool any = false;
    for (const auto& [name, symbol] : available) {
      if (wildcard ? !glob_match(pattern, name) : pattern != name) continue;
      any = true;
      take(name, symbol);
      if (!wildcard) break;
    }
    if (!any && !wildcard) {
      for (const auto& [name, symbol] : parameters) {
        if (pattern != name) continue;
        any = true;
        take(name, symbol);
        break;
      }
    }
    if (!any) {
      std::vector<std::string> names;
      for (const auto& entry : available) names.push_back(entry.first);
      if (!wildcard)
        for (const auto& entry : parameters) names.push_back(entry.first);
      std::string hint;
      for (const auto& c : closest_names(pattern, names)) hint += (hint.empty() ? "" : ", ") + c;
      throw ModelError("output '" + pattern + "' matches no variable" +
                       std::string(wildcard ? "" : " or parameter") +
                       (hint.empty() ? "" : "; did you mean " + hint + "?"));
    }
  }
  return selected;
}

}  // namespace causeway::pipeline
