#include "components/Blocks/Continuous/PI.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

PI::PI() {
  k = parameter("k", "", 1.0, "Gain");
  T = parameter("T", "s", 1.0, "Time Constant (T>0 required)");
  declare_init_type(Init::NoInit);
  x_start = parameter("x_start", "", 0.0, "Initial or guess value of state");
  y_start = parameter("y_start", "", 0.0, "Initial value of output");
  model::Variable& state = add_variable("x", "", {.description = "State of block"});
  state.start = x_start;
  x = state.expr();
}

void PI::equations(model::Equations& eq) const {
  eq.add(der(x) == u / T);
  eq.add(y == k * (x + u));
  if (init() == Init::SteadyState) add_steady_state(eq, {x});
  if (init() == Init::InitialState) add_initial_values(eq, {{x, x_start}});
  if (init() == Init::InitialOutput) add_initial_values(eq, {{y, y_start}});
}

CAUSEWAY_COMPONENT(PI, "Blocks.Continuous.PI",
                   "Proportional-Integral controller: der(x) = u/T, y = k*(x + u)");

}  // namespace causeway::components::blocks
