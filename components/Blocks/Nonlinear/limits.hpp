#pragma once
// The limiting shapes shared by the Blocks.Nonlinear blocks and the limited
// Blocks.Continuous blocks (LimIntegrator, LimPID), as MSL 4.0 writes them.
#include "core/symbolic/expr.hpp"

namespace causeway::components::blocks {

// smooth(0, if u > upper then upper else if u < lower then lower else u)
inline symbolic::Expr limited(const symbolic::Expr& u, const symbolic::Expr& upper,
                              const symbolic::Expr& lower) {
  using symbolic::Expr;
  Expr shape = if_then_else(greater(u, upper), upper, if_then_else(less(u, lower), lower, u));
  return Expr::create(symbolic::Op::Smooth, {Expr(0.0), shape});
}

// MSL's `strict` choice: the relations of `e` inside noEvent(..) when strict.
inline symbolic::Expr strict_or_not(const symbolic::Expr& strict, const symbolic::Expr& e) {
  return if_then_else(strict, no_event(e), e);
}

}  // namespace causeway::components::blocks
