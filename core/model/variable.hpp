#pragma once
// Declarations a component makes: parameters (fixed during a run) and
// variables (unknowns of the DAE), with the attributes Modelica gives them.
#include <optional>
#include <string>

#include "core/common/source_location.hpp"
#include "core/symbolic/expr.hpp"

namespace causeway::model {

class Component;

enum class StateSelect { Never, Avoid, Default, Prefer, Always };
// Parses "never", "avoid", "default", "prefer", "always" (ModelError otherwise).
StateSelect parse_state_select(const std::string& text, const SourceLocation& where = {});
const char* to_string(StateSelect s);

// Role of a variable in a connector (NETLIST.md section 2).
enum class ConnectorRole { None, Potential, Flow, Input, Output };

enum class Variability { Continuous, Discrete };
enum class ValueKind { Real, Integer, Boolean };

struct Parameter {
  std::string name;  // local name in its component
  symbolic::SymbolId symbol = 0;
  std::string unit;  // SI unit string, "" for dimensionless
  std::string description;
  symbolic::Expr binding;  // default value or the modifier's expression over parameters
  bool is_integer = false;
  bool is_boolean = false;
  std::optional<double> min, max;
  SourceLocation where;  // of the modifier, when one was given
  Component* owner = nullptr;

  symbolic::Expr expr() const { return symbolic::Expr::symbol(symbol); }
};

struct Variable {
  std::string name;  // local name; empty for a connector that is its own value (RealInput)
  symbolic::SymbolId symbol = 0;
  std::string unit;
  std::string description;
  ConnectorRole role = ConnectorRole::None;
  Variability variability = Variability::Continuous;
  ValueKind kind = ValueKind::Real;
  std::optional<symbolic::Expr> start;  // over parameters
  bool fixed = false;
  std::optional<double> nominal{};
  StateSelect state_select = StateSelect::Default;
  SourceLocation where;
  Component* owner = nullptr;

  symbolic::Expr expr() const { return symbolic::Expr::symbol(symbol); }
};

// What a component passes when declaring a variable.
struct VariableOptions {
  std::optional<double> start{};
  bool fixed = false;
  std::optional<double> nominal{};
  StateSelect state_select = StateSelect::Default;
  std::string description;
};

}  // namespace causeway::model
