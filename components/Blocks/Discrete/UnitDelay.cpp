#include "components/Blocks/Discrete/UnitDelay.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

void UnitDelay::equations(model::Equations& eq) const {
  Expr not_initial = Expr::create(Op::Not, {Expr::create(Op::Initial, {})});
  Expr fire = Expr::create(Op::And, {sample_trigger(), not_initial});
  eq.add(y == if_then_else(fire, pre(u), pre(y)));
}

CAUSEWAY_COMPONENT(UnitDelay, "Blocks.Discrete.UnitDelay",
                   "Unit delay: y is u of the previous sample instant, y_start before");

}  // namespace causeway::components::blocks
