#pragma once
// An equation lhs = rhs, with where it came from for diagnostics.
//   eq.add(C * der(v) == i);     // operator== on expressions builds an equation
#include <string>
#include <vector>

#include "core/common/source_location.hpp"
#include "core/symbolic/expr.hpp"

namespace causeway::model {

struct Equation {
  symbolic::Expr lhs;
  symbolic::Expr rhs;
  std::string origin;    // component path ("" for the top level)
  SourceLocation where;  // netlist location, when the equation was written there
  std::string text;      // as written, when from a netlist

  symbolic::Expr residual() const { return lhs - rhs; }
};

// Collects equations while a component states them.
class Equations {
 public:
  void add(Equation equation) { list_.push_back(std::move(equation)); }
  std::vector<Equation>& list() { return list_; }

 private:
  std::vector<Equation> list_;
};

}  // namespace causeway::model

namespace causeway::symbolic {
// Deliberately returns an Equation, not bool: Expr identity is Expr::same().
inline model::Equation operator==(const Expr& lhs, const Expr& rhs) { return {lhs, rhs, {}, {}, {}}; }
}  // namespace causeway::symbolic
