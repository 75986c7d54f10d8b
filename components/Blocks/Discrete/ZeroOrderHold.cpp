#include "components/Blocks/Discrete/ZeroOrderHold.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

void ZeroOrderHold::equations(model::Equations& eq) const {
  Expr fire = Expr::create(Op::Or, {sample_trigger(), Expr::create(Op::Initial, {})});
  eq.add(ySample == if_then_else(fire, u, pre(ySample)));
  eq.add(y == pre(ySample));
}

CAUSEWAY_COMPONENT(ZeroOrderHold, "Blocks.Discrete.ZeroOrderHold",
                   "Zero order hold: y holds u sampled at startTime + k*samplePeriod");

}  // namespace causeway::components::blocks
