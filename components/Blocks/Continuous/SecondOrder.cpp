#include "components/Blocks/Continuous/SecondOrder.hpp"

#include "components/Blocks/Continuous/state_start.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

SecondOrder::SecondOrder() {
  k = parameter("k", "", 1.0, "Gain");
  w = parameter("w", "rad/s", 1.0, "Angular frequency");
  D = parameter("D", "", 1.0, "Damping");
  declare_init_type(Init::NoInit);
  y_start = parameter("y_start", "", 0.0, "Initial or guess value of output (= state)");
  yd_start =
      parameter("yd_start", "", 0.0, "Initial or guess value of derivative of output (= state)");
  set_output_start(*this, y_start);
  model::Variable& derivative = add_variable("yd", "", {.description = "Derivative of y"});
  derivative.start = yd_start;
  yd = derivative.expr();
}

void SecondOrder::equations(model::Equations& eq) const {
  eq.add(der(y) == yd);
  eq.add(der(yd) == w * (w * (k * u - y) - 2.0 * D * yd));
  if (init() == Init::SteadyState) add_steady_state(eq, {y, yd});
  if (init() == Init::InitialState || init() == Init::InitialOutput)
    add_initial_values(eq, {{y, y_start}, {yd, yd_start}});
}

CAUSEWAY_COMPONENT(SecondOrder, "Blocks.Continuous.SecondOrder",
                   "Second order transfer function block k/((s/w)^2 + 2*D*(s/w) + 1)");

}  // namespace causeway::components::blocks
