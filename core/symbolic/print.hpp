#pragma once
// Printing in Modelica syntax, with the fewest parentheses precedence allows.
#include <string>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

std::string to_modelica(const Expr& e);
// Numbers printed so that they read back as the same double.
std::string format_number(double value);

}  // namespace causeway::symbolic
