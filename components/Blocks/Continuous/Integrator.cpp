#include "components/Blocks/Continuous/Integrator.hpp"

#include "components/Blocks/Continuous/state_start.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Integrator::Integrator() {
  k = parameter("k", "", 1.0, "Integrator gain");
  y_start = parameter("y_start", "", 0.0, "Initial or guess value of output (= state)");
  set_output_start(*this, y_start, /*fixed=*/true);
}

CAUSEWAY_COMPONENT(Integrator, "Blocks.Continuous.Integrator",
                   "Output the integral of the input signal: der(y) = k*u");

}  // namespace causeway::components::blocks
