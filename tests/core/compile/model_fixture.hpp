#pragma once
// Test helper: an example netlist analyzed into a DaeForm, and name lookups
// over the form, for the compile tests.
#include <stdexcept>
#include <string>

#include "core/analysis/analyze.hpp"
#include "tests/core/analysis/netlist_model.hpp"

namespace causeway::testing {

inline analysis::DaeForm analyzed_example(const std::string& relative) {
  return analysis::analyze(simplify_example(relative));
}

inline int slot_index(const analysis::DaeForm& form, const std::string& name) {
  for (std::size_t k = 0; k < form.slots.size(); ++k)
    if (form.slots[k].name == name) return static_cast<int>(k);
  throw std::logic_error("no slot " + name);
}

inline symbolic::SymbolId declared_symbol(const analysis::DaeForm& form, const std::string& name) {
  for (const auto& [n, s] : form.declared_order)
    if (n == name) return s;
  for (const auto& a : form.aliases)
    if (a.name == name) return a.symbol;
  for (const auto& a : form.assignments)
    if (a.name == name) return a.symbol;
  for (const auto& s : form.slots)
    if (s.name == name) return s.symbol;
  throw std::logic_error("no variable " + name);
}

}  // namespace causeway::testing
