#include "core/netlist/value.hpp"

#include "core/common/error.hpp"
#include "core/netlist/units.hpp"

namespace causeway::netlist {

const ValueSyntax* ValueSyntax::field(std::string_view key) const {
  for (const auto& [name, value] : fields)
    if (name.value == key) return &value;
  return nullptr;
}

std::string describe_kind(ValueSyntax::Kind kind) {
  switch (kind) {
    case ValueSyntax::Kind::Null:
      return "no value";
    case ValueSyntax::Kind::Number:
      return "a number";
    case ValueSyntax::Kind::Boolean:
      return "a Boolean";
    case ValueSyntax::Kind::String:
      return "a string";
    case ValueSyntax::Kind::List:
      return "a list";
    case ValueSyntax::Kind::Mapping:
      return "a mapping";
  }
  return "?";
}

ExprNodePtr value_expression(const ValueSyntax& value, std::string_view expected_unit) {
  auto literal = [&](ExprNode::Kind kind) {
    auto node = std::make_shared<ExprNode>();
    node->kind = kind;
    node->where = value.where;
    return node;
  };
  switch (value.kind) {
    case ValueSyntax::Kind::Number: {
      auto node = literal(ExprNode::Kind::Number);
      node->number = value.number;
      return node;
    }
    case ValueSyntax::Kind::Boolean: {
      auto node = literal(ExprNode::Kind::Boolean);
      node->boolean = value.boolean;
      return node;
    }
    case ValueSyntax::Kind::String: {
      if (!looks_like_quantity(value.text)) return parse_expression(value.text, value.where);
      auto node = literal(ExprNode::Kind::Number);
      node->number = quantity_to_si(value.text, expected_unit, value.where);
      return node;
    }
    default:
      throw ModelError(
          "expected a number, a quantity or an expression, not " + describe_kind(value.kind),
          value.where);
  }
}

double value_to_number(const ValueSyntax& value, std::string_view expected_unit,
                       const NumericResolver& resolve_name) {
  return evaluate(*value_expression(value, expected_unit), resolve_name);
}

std::vector<double> value_to_vector(const ValueSyntax& value, std::string_view expected_unit,
                                    const NumericResolver& resolve_name) {
  if (value.kind != ValueSyntax::Kind::List)
    return {value_to_number(value, expected_unit, resolve_name)};
  std::vector<double> out;
  for (const auto& item : value.items)
    out.push_back(value_to_number(item, expected_unit, resolve_name));
  return out;
}

std::vector<std::vector<double>> value_to_matrix(const ValueSyntax& value,
                                                 std::string_view expected_unit,
                                                 const NumericResolver& resolve_name) {
  if (value.kind != ValueSyntax::Kind::List)
    throw ModelError("expected a matrix (a list of lists), not " + describe_kind(value.kind),
                     value.where);
  std::vector<std::vector<double>> rows;
  for (const auto& row : value.items) {
    if (row.kind != ValueSyntax::Kind::List)
      throw ModelError("expected a matrix row (a list), not " + describe_kind(row.kind), row.where);
    rows.push_back(value_to_vector(row, expected_unit, resolve_name));
    if (rows.back().size() != rows.front().size())
      throw ModelError("matrix row has " + std::to_string(rows.back().size()) +
                           " entries, the first row " + std::to_string(rows.front().size()),
                       row.where);
  }
  return rows;
}

}  // namespace causeway::netlist
