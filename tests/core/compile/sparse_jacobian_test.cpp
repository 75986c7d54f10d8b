// Tests of core/compile/sparse_jacobian.cpp: the symbolic Jacobian in
// compressed sparse column order, y and y' sharing one column.
#include "core/compile/sparse_jacobian.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/symbolic/analysis.hpp"

namespace causeway::compile {
namespace {

using symbolic::Expr;

TEST(SparseJacobian, PatternAndEntriesOfASmallSystem) {
  symbolic::SymbolId x = symbolic::new_symbol("x"), y = symbolic::new_symbol("y");
  symbolic::SymbolId dx = symbolic::new_symbol("der(x)"), cj = symbolic::new_symbol("cj");
  symbolic::SymbolId p = symbolic::new_symbol("p");
  Expr X = Expr::symbol(x), Y = Expr::symbol(y), DX = Expr::symbol(dx), P = Expr::symbol(p);
  // r0 = der(x) + p*x*y,  r1 = y - sin(x) (no y' column for y: algebraic)
  std::vector<Expr> residuals{DX + P * X * Y, Y - sin(X)};
  std::vector<ColumnSymbol> columns{{x, 0, 1.0}, {dx, 0, Expr::symbol(cj)}, {y, 1, 1.0}};
  SymbolicJacobian jacobian = symbolic_jacobian(residuals, 2, columns);
  EXPECT_EQ(jacobian.pattern.size, 2);
  EXPECT_EQ(jacobian.pattern.column_starts, (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(jacobian.pattern.row_indices, (std::vector<int>{0, 1, 0, 1}));
  ASSERT_EQ(jacobian.entries.size(), 4u);
  auto at = [&](const Expr& e) {
    return symbolic::evaluate(e, [&](symbolic::SymbolId s) {
      if (s == x) return 0.5;
      if (s == y) return 2.0;
      if (s == cj) return 100.0;
      if (s == p) return 3.0;
      return 0.0;
    });
  };
  EXPECT_DOUBLE_EQ(at(jacobian.entries[0]), 3.0 * 2.0 + 100.0);  // dr0/dx + cj dr0/dx'
  EXPECT_DOUBLE_EQ(at(jacobian.entries[1]), -std::cos(0.5));     // dr1/dx
  EXPECT_DOUBLE_EQ(at(jacobian.entries[2]), 3.0 * 0.5);          // dr0/dy
  EXPECT_DOUBLE_EQ(at(jacobian.entries[3]), 1.0);                // dr1/dy
}

TEST(SparseJacobian, EmptyColumnsStillHaveStarts) {
  symbolic::SymbolId x = symbolic::new_symbol("x");
  std::vector<Expr> residuals{Expr::symbol(x) - 1.0, Expr(0.0)};
  SymbolicJacobian jacobian = symbolic_jacobian(residuals, 3, {{x, 2, 1.0}});
  EXPECT_EQ(jacobian.pattern.column_starts, (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(jacobian.pattern.row_indices, (std::vector<int>{0}));
  EXPECT_EQ(jacobian.pattern.nonzeros(), 1);
}

}  // namespace
}  // namespace causeway::compile
