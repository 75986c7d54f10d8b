#pragma once
// The built-in functions of netlist expressions (NETLIST.md 1.3), shared by
// numeric evaluation and the conversion to symbolic expressions, so both
// accept the same names and give the same "did you mean" hints.
#include <string_view>

#include "core/netlist/expression_syntax.hpp"

namespace causeway::netlist {

struct BuiltinFunction {
  std::string_view name;
  int arguments;
  // Has a value from its arguments alone (sin, min, noEvent, smooth, homotopy);
  // false for der, pre, edge, change, initial, sample, delay, which need a simulation.
  bool numeric;
};

// The built-in called by `call` (a Kind::Call node). Throws ModelError at the
// call for an unknown name (listing close names), for a wrong number of
// arguments, and for reinit, which is a statement of a when block, not a function.
const BuiltinFunction& check_builtin_call(const ExprNode& call);

}  // namespace causeway::netlist
