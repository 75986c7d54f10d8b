#include "components/Blocks/Logical/Hysteresis.hpp"

#include "components/Blocks/Logical/boolean_start.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

Hysteresis::Hysteresis()
    : u(connector<domains::blocks::RealInput>("u").value),
      y(connector<domains::blocks::BooleanOutput>("y").value) {
  uLow = parameter("uLow", "", 0.0, "If y = true and u < uLow, switch to y = false");
  uHigh = parameter("uHigh", "", 1.0, "If y = false and u > uHigh, switch to y = true");
  pre_y_start = boolean_parameter("pre_y_start", false, "Value of pre(y) at initial time");
  set_output_start(*this, "y", pre_y_start);
}

void Hysteresis::equations(model::Equations& eq) const {
  Expr was_on = pre(y);
  Expr turn_on = Expr::create(Op::And, {Expr::create(Op::Not, {was_on}), greater(u, uHigh)});
  Expr stay_on = Expr::create(Op::And, {was_on, greater_equal(u, uLow)});
  eq.add(y == Expr::create(Op::Or, {turn_on, stay_on}));
}

CAUSEWAY_COMPONENT(Hysteresis, "Blocks.Logical.Hysteresis",
                   "Transform Real to Boolean signal with hysteresis between uLow and uHigh");

}  // namespace causeway::components::blocks
