#include "components/Blocks/Nonlinear/SlewRateLimiter.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

SlewRateLimiter::SlewRateLimiter() {
  Rising = parameter("Rising", "1/s", 1.0, "Maximum rising slew rate [+small..+inf)");
  Falling =
      add_parameter("Falling", "1/s", -Rising, "Maximum falling slew rate (-inf..-small]").expr();
  Td = parameter("Td", "s", 0.001, "Derivative time constant");
  strict = boolean_parameter("strict", false, "= true, if strict limits with noEvent(..)");
  val = variable("val", "1/s", {.description = "Unlimited slew rate (u - y)/Td"});
  add_initial_equation(y == u);
}

void SlewRateLimiter::equations(model::Equations& eq) const {
  using symbolic::Expr;
  eq.add(val == (u - y) / Td);
  Expr rate =
      if_then_else(less(val, Falling), Falling, if_then_else(greater(val, Rising), Rising, val));
  Expr strict_rate = Expr::create(
      symbolic::Op::Smooth,
      {Expr(1.0), if_then_else(no_event(less(val, Falling)), Falling,
                               if_then_else(no_event(greater(val, Rising)), Rising, val))});
  eq.add(der(y) == if_then_else(strict, strict_rate, rate));
}

CAUSEWAY_COMPONENT(SlewRateLimiter, "Blocks.Nonlinear.SlewRateLimiter",
                   "Limit the slew rate of a signal: Falling <= der(y) <= Rising");

}  // namespace causeway::components::blocks
