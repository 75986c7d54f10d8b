#pragma once
// Which variables go into the result (NETLIST.md 1, 4): exact names or `*`
// patterns, expanded in declaration order; every variable when none is given.
#include <string>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::pipeline {

struct SelectedOutput {
  std::string name;
  symbolic::SymbolId symbol;
};

// `available`: every name that may be written, in declaration order.
// ModelError for a pattern that matches nothing, naming the closest names.
std::vector<SelectedOutput> select_outputs(
    const std::vector<std::string>& patterns,
    const std::vector<std::pair<std::string, symbolic::SymbolId>>& available);

// `*` matches any run of characters (dots and brackets included).
bool glob_match(const std::string& pattern, const std::string& name);

}  // namespace causeway::pipeline
