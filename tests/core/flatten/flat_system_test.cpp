// Tests of core/flatten/flat_system.cpp: equation descriptions and the
// Modelica-like listing of `causeway flatten`.
#include "core/flatten/flat_system.hpp"

#include <gtest/gtest.h>

namespace causeway::flatten {
namespace {

using symbolic::Expr;

TEST(FlatEquation, DescribeUsesTheWrittenTextAndLocation) {
  Expr v = Expr::symbol(symbolic::new_symbol("R1.v")),
       i = Expr::symbol(symbolic::new_symbol("R1.i"));
  FlatEquation written{v, 2.0 * i, "R1", {"rc.yaml", 12, 5}, "v = R*i"};
  EXPECT_EQ(written.describe(), "R1: v = R*i (rc.yaml:12:5)");
  FlatEquation generated{v, 2.0 * i, "", {}, ""};
  EXPECT_EQ(generated.describe(), "R1.v = 2*R1.i");
  EXPECT_TRUE(generated.residual().same(v - 2.0 * i));
}

TEST(FlatSystem, ListingHasParametersVariablesAndBothEquationSections) {
  FlatSystem flat;
  flat.model_name = "Tiny";
  symbolic::SymbolId k = symbolic::new_symbol("k"), x = symbolic::new_symbol("x");
  flat.parameters.push_back({k, "k", "1/s", "", Expr(2.0), 2.0, {}});
  FlatVariable variable;
  variable.symbol = x;
  variable.name = "x";
  variable.start = Expr(1.5);
  variable.fixed = true;
  flat.variables.push_back(variable);
  flat.equations.push_back(
      {symbolic::der(Expr::symbol(x)), -(Expr::symbol(k) * Expr::symbol(x)), "", {}, ""});
  flat.initial_equations.push_back({Expr::symbol(x), Expr(1.5), "", {}, ""});
  EXPECT_EQ(flat.to_string(),
            "model Tiny\n"
            "  parameter Real k(unit = \"1/s\") = 2;\n"
            "  Real x(start = 1.5, fixed = true);\n"
            "equation\n"
            "  der(x) = -(k*x);\n"
            "initial equation\n"
            "  x = 1.5;\n"
            "end Tiny;\n");
}

}  // namespace
}  // namespace causeway::flatten
