#pragma once
// Which variables go into the result (NETLIST.md 1, 4): exact names or `*`
// patterns, expanded in declaration order; every variable when none is given.
// A parameter may be named exactly (`R1.R`): a constant column, so that a
// batch of runs with --set records the value each run used. Patterns match
// variables only, so `*.T` stays the temperatures that vary.
#include <string>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::pipeline {

struct SelectedOutput {
  std::string name;
  symbolic::SymbolId symbol;
};

using NamedSymbols = std::vector<std::pair<std::string, symbolic::SymbolId>>;

// `available`: every variable that may be written, in declaration order;
// `parameters`: those that may be named exactly. ModelError for a pattern
// that matches nothing, naming the closest names.
std::vector<SelectedOutput> select_outputs(const std::vector<std::string>& patterns,
                                           const NamedSymbols& available,
                                           const NamedSymbols& parameters = {});

// `*` matches any run of characters (dots and brackets included).
bool glob_match(const std::string& pattern, const std::string& name);

}  // namespace causeway::pipeline
