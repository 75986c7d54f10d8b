#include "components/Blocks/Continuous/FirstOrder.hpp"

#include "components/Blocks/Continuous/state_start.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

FirstOrder::FirstOrder() {
  k = parameter("k", "", 1.0, "Gain");
  T = parameter("T", "s", 1.0, "Time Constant");
  declare_init_type(Init::NoInit);
  y_start = parameter("y_start", "", 0.0, "Initial or guess value of output (= state)");
  set_output_start(*this, y_start);
}

void FirstOrder::equations(model::Equations& eq) const {
  eq.add(der(y) == (k * u - y) / T);
  if (init() == Init::SteadyState) add_steady_state(eq, {y});
  if (init() == Init::InitialState || init() == Init::InitialOutput)
    add_initial_values(eq, {{y, y_start}});
}

CAUSEWAY_COMPONENT(FirstOrder, "Blocks.Continuous.FirstOrder",
                   "First order transfer function block k/(T*s + 1): der(y) = (k*u - y)/T");

}  // namespace causeway::components::blocks
