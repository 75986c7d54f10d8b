#include "components/Blocks/Math/RootMeanSquare.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

RootMeanSquare::RootMeanSquare() {
  f = parameter("f", "Hz", 50.0, "Base frequency");
  x0 = parameter("x0", "", 0.0, "Start value of integrator state");
  t0 = start_time_parameter(*this);
  mean = declare_period_mean(*this, "x", "Integrator state of u^2", "y_last",
                             "Last sampled mean value of u^2", x0);
}

void RootMeanSquare::equations(model::Equations& eq) const {
  period_mean_equations(eq, mean, u * u, f, t0, /*nonnegative=*/symbolic::Expr(1.0));
  eq.add(y == sqrt(mean.y_last));
}

CAUSEWAY_COMPONENT(RootMeanSquare, "Blocks.Math.RootMeanSquare",
                   "Calculate root mean square over period 1/f: y = sqrt(f*integral of u^2 over "
                   "the last period), updated at the end of each period");

}  // namespace causeway::components::blocks
