#pragma once
// The symbolic sparse Jacobian of a list of residuals with respect to chosen
// unknowns, in compressed sparse column order. Each unknown column is a sum of
// symbols with weights: the DAE's iteration matrix uses column j = y_j + cj*y'_j.
#include <cstdint>
#include <span>
#include <utility>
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

// The gradients of a list of residuals (symbolic::gradient of each), made
// once: the DAE's iteration matrix and the initial problem's Jacobian
// differentiate the same residuals, and differentiating is most of the cost
// of compiling a large model.
class ResidualGradients {
 public:
  ResidualGradients() = default;
  // The partials with respect to `unknowns` only (the Jacobians' column symbols).
  ResidualGradients(std::span<const symbolic::Expr> residuals, std::span<const symbolic::SymbolId> unknowns);
  std::size_t size() const { return starts_.empty() ? 0 : starts_.size() - 1; }
  // (symbol, partial derivative) of residual k for the symbols among the
  // unknowns, in the order symbolic::gradient gives them.
  std::span<const std::pair<symbolic::SymbolId, symbolic::Expr>> of(std::size_t k) const {
    return std::span(partials_).subspan(starts_[k], starts_[k + 1] - starts_[k]);
  }

 private:
  std::vector<std::uint32_t> starts_;
  std::vector<std::pair<symbolic::SymbolId, symbolic::Expr>> partials_;
};

// `known` (optional): the gradients of the first known->size() residuals,
// with respect to (at least) the column symbols; those residuals are then
// not differentiated again.
SymbolicJacobian symbolic_jacobian(const std::vector<symbolic::Expr>& residuals, int columns,
                                   const std::vector<ColumnSymbol>& column_symbols,
                                   const ResidualGradients* known = nullptr);

}  // namespace causeway::compile
