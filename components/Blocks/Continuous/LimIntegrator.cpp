#include "components/Blocks/Continuous/LimIntegrator.hpp"

#include "components/Blocks/Continuous/state_start.hpp"
#include "components/Blocks/Nonlinear/limits.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

LimIntegrator::LimIntegrator() {
  k = parameter("k", "", 1.0, "Integrator gain");
  outMax = parameter("outMax", "", 1.0, "Upper limit of output");
  outMin = add_parameter("outMin", "", -outMax, "Lower limit of output").expr();
  declare_init_type(Init::InitialState);
  y_start = parameter("y_start", "", 0.0,
                      "Initial or guess value of output (must be in the limits outMin .. outMax)");
  strict = boolean_parameter("strict", false, "= true, if strict limits with noEvent(..)");
  set_output_start(*this, y_start);
}

void LimIntegrator::equations(model::Equations& eq) const {
  using symbolic::Expr;
  using symbolic::Op;
  Expr rate = k * u;
  Expr at_lower = Expr::create(Op::And, {less(y, outMin), less(rate, 0.0)});
  Expr at_upper = Expr::create(Op::And, {greater(y, outMax), greater(rate, 0.0)});
  Expr saturated = Expr::create(Op::Or, {at_lower, at_upper});
  eq.add(der(y) == strict_or_not(strict, if_then_else(saturated, 0.0, rate)));
  if (init() == Init::SteadyState) add_steady_state(eq, {y});
  if (init() == Init::InitialState || init() == Init::InitialOutput)
    add_initial_values(eq, {{y, y_start}});
}

CAUSEWAY_COMPONENT(
    LimIntegrator, "Blocks.Continuous.LimIntegrator",
    "Integrator with limited value of the output: der(y) = k*u within outMin .. outMax");

}  // namespace causeway::components::blocks
