#pragma once
// The symbolic sparse Jacobian of a list of residuals with respect to chosen
// unknowns, in compressed sparse column order. Each unknown column is a sum of
// symbols with weights: the DAE's iteration matrix uses column j = y_j + cj*y'_j.
#include <vector>

#include "core/solve/dae_problem.hpp"
#include "core/symbolic/expr.hpp"

namespace causeway::compile {

struct ColumnSymbol {
  symbolic::SymbolId symbol;
  int column;
  symbolic::Expr weight;  // 1, or cj for y'
};

struct SymbolicJacobian {
  solve::SparsityPattern pattern;
  std::vector<symbolic::Expr> entries;  // in pattern order
};

SymbolicJacobian symbolic_jacobian(const std::vector<symbolic::Expr>& residuals, int columns,
                                   const std::vector<ColumnSymbol>& column_symbols);

}  // namespace causeway::compile
