#include "components/Blocks/Nonlinear/DeadZone.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

DeadZone::DeadZone() {
  uMax = parameter("uMax", "", 1.0, "Upper limits of dead zones");
  uMin = add_parameter("uMin", "", -uMax, "Lower limits of dead zones").expr();
}

void DeadZone::equations(model::Equations& eq) const {
  using symbolic::Expr;
  Expr shape = if_then_else(greater(u, uMax), u - uMax, if_then_else(less(u, uMin), u - uMin, 0.0));
  eq.add(y == Expr::create(symbolic::Op::Smooth, {Expr(0.0), shape}));
}

CAUSEWAY_COMPONENT(DeadZone, "Blocks.Nonlinear.DeadZone",
                   "Provide a region of zero output between uMin and uMax");

}  // namespace causeway::components::blocks
