#pragma once
// From a ValueSyntax (a parameter value or modifier as written) to numbers,
// for a declaration with a known unit (NETLIST.md 1.1):
//   a Number is SI already; a Boolean is 1 or 0; a quantity string "25 kV" is
//   converted and dimension-checked against `expected_unit`; any other string
//   is an expression over names the caller resolves ("2*R0").
// Lists give vectors, lists of lists matrices. Records, enumerations and
// file names are strings the instantiation stage interprets itself.
#include <string_view>
#include <vector>

#include "core/netlist/evaluate.hpp"
#include "core/netlist/netlist_ast.hpp"

namespace causeway::netlist {

// The scalar `value` as an expression tree: Number and Boolean literals, a
// quantity as a Number node holding its SI value, other strings parsed.
// Throws ModelError for null, list and mapping values.
ExprNodePtr value_expression(const ValueSyntax& value, std::string_view expected_unit);

double value_to_number(const ValueSyntax& value, std::string_view expected_unit,
                       const NumericResolver& resolve_name);
// A list of scalars (a single scalar gives a vector of one).
std::vector<double> value_to_vector(const ValueSyntax& value, std::string_view expected_unit,
                                    const NumericResolver& resolve_name);
// A list of equally long lists; throws ModelError at the first ragged row.
std::vector<std::vector<double>> value_to_matrix(const ValueSyntax& value,
                                                 std::string_view expected_unit,
                                                 const NumericResolver& resolve_name);

// "a number", "a list", ... for messages.
std::string describe_kind(ValueSyntax::Kind kind);

}  // namespace causeway::netlist
