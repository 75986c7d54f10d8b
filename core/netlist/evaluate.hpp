#pragma once
// Numeric value of an expression syntax tree: parameter expressions such as
// "2*R0", "sqrt(L*C)", "N-1" and loop ranges. Names are resolved by the caller,
// who knows the scopes; relations and logic give 1 (true) or 0 (false), and
// the numeric built-ins of NETLIST.md 1.3 are evaluated (noEvent(e), smooth(k, e)
// and homotopy(a, s) give e and a). der, pre, sample, ... are errors here.
#include <functional>

#include "core/netlist/expression_syntax.hpp"

namespace causeway::netlist {

// Called with each Kind::Name node; returns its value or throws ModelError.
using NumericResolver = std::function<double(const ExprNode& name)>;

double evaluate(const ExprNode& node, const NumericResolver& resolve_name);

// evaluate() of an expression that must be an integer (a count, a subscript,
// a range bound); throws ModelError at the node if it is not.
long evaluate_integer(const ExprNode& node, const NumericResolver& resolve_name);

}  // namespace causeway::netlist
