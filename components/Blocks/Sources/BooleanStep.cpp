#include "components/Blocks/Sources/BooleanStep.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;

BooleanStep::BooleanStep() {
  startTime = parameter("startTime", "s", 0.0, "Time instant of step start");
  startValue = boolean_parameter("startValue", false, "Output before startTime");
}

void BooleanStep::equations(model::Equations& eq) const {
  Expr after = greater_equal(Expr::time(), startTime);
  eq.add(y == if_then_else(after, Expr::create(symbolic::Op::Not, {startValue}), startValue));
}

CAUSEWAY_COMPONENT(BooleanStep, "Blocks.Sources.BooleanStep",
                   "Generate step signal of type Boolean: startValue, then not startValue "
                   "from startTime on");

}  // namespace causeway::components::blocks
