#pragma once
// Alias elimination: equations a = b, a = -b and a = c (c constant or over
// parameters) remove a variable each. Eliminated variables stay available as
// outputs through the alias table.
#include <string>
#include <vector>

#include "core/flatten/flat_system.hpp"

namespace causeway::simplify {

struct Alias {
  symbolic::SymbolId symbol = 0;
  std::string name;
  symbolic::Expr value;  // ±representative, or an expression over parameters
};

struct SimplifiedSystem {
  flatten::FlatSystem system;  // the remaining variables and equations
  std::vector<Alias> aliases;  // in the order the variables were declared
};

SimplifiedSystem eliminate_aliases(flatten::FlatSystem flat);

}  // namespace causeway::simplify
