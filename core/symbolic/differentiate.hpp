#pragma once
// Symbolic differentiation (separate from the kernel, STYLE.md lesson 3).
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

// d e / d symbol. Relations and discrete operations have zero derivative;
// if-then-else differentiates its branches.
Expr differentiate(const Expr& e, SymbolId wrt);

// Total time derivative for index reduction. `derivative_of(id)` returns the
// expression of d(symbol)/dt: a derivative symbol for unknowns, 0 for parameters.
// Der nodes must have been replaced by symbols before.
Expr differentiate_time(const Expr& e, const std::function<Expr(SymbolId)>& derivative_of);

// If residual = a*v + b with a, b free of v, returns the solution v = -b/a and
// the coefficient a; nullopt when v occurs non-linearly (or not at all).
struct LinearSolution {
  Expr value;
  Expr coefficient;
};
std::optional<LinearSolution> solve_linear(const Expr& residual, SymbolId v);

}  // namespace causeway::symbolic

namespace causeway::symbolic {

// All first partial derivatives of `e` at once (reverse accumulation, one sweep
// over the DAG): the pairs (symbol, d e / d symbol) for every symbol in e whose
// partial is not identically zero, in first-occurrence order.
std::vector<std::pair<SymbolId, Expr>> gradient(const Expr& e);
// As gradient, into `result` (cleared first), for callers that reuse one.
void gradient_into(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result);
// As gradient_into, but only the partials with respect to the symbols that
// `wanted` marks (wanted[id] != 0; ids past its end are not wanted). The
// others are not formed at all: a Jacobian over the unknowns needs no
// derivatives with respect to parameters, which are most of the symbols.
void gradient_into(const Expr& e, std::vector<std::pair<SymbolId, Expr>>& result,
                   std::span<const std::uint8_t> wanted);

}  // namespace causeway::symbolic
