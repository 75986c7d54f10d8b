#include "components/Blocks/Math/Mean.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Mean::Mean() {
  f = parameter("f", "Hz", 50.0, "Base frequency");
  x0 = parameter("x0", "", 0.0, "Start value of integrator state");
  yGreaterOrEqualZero =
      boolean_parameter("yGreaterOrEqualZero", false,
                        "= true, if output y is guaranteed to be >= 0 for the exact solution");
  t0 = start_time_parameter(*this);
  mean =
      declare_period_mean(*this, "x", "Integrator state", "y_last", "Last sampled mean value", x0);
}

void Mean::equations(model::Equations& eq) const {
  period_mean_equations(eq, mean, u, f, t0, yGreaterOrEqualZero);
  eq.add(y == mean.y_last);
}

CAUSEWAY_COMPONENT(Mean, "Blocks.Math.Mean",
                   "Calculate mean over period 1/f: y = f*integral of u over the last period, "
                   "updated at the end of each period");

}  // namespace causeway::components::blocks
