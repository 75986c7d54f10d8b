#include "components/Blocks/Continuous/FirstOrder.hpp"

#include "components/Blocks/Continuous/state_start.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

FirstOrder::FirstOrder() {
  k = parameter("k", "", 1.0, "Gain");
  T = parameter("T", "s", 1.0, "Time Constant");
  y_start = parameter("y_start", "", 0.0, "Initial or guess value of output (= state)");
  set_output_start(*this, y_start, /*fixed=*/false);
}

CAUSEWAY_COMPONENT(FirstOrder, "Blocks.Continuous.FirstOrder",
                   "First order transfer function block k/(T*s + 1): der(y) = (k*u - y)/T");

}  // namespace causeway::components::blocks
