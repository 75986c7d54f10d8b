#pragma once
// Blocks.Math.Mean: calculate mean over period 1/f (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  f [Hz] = 50                 base frequency
//               x0 = 0                      start value of integrator state
//               yGreaterOrEqualZero = false  = true, if output y is guaranteed to be >= 0
//                                           for the exact solution
//               t0 [s] = 0                  start time of simulation (see period_mean.hpp)
//   variables   x (integrator state, start x0, fixed), y_last (discrete, start 0)
//   equations   der(x) = u
//               when sample(t0 + 1/f, 1/f) then
//                 y_last = if not yGreaterOrEqualZero then f*pre(x) else max(0.0, f*pre(x));
//                 reinit(x, 0);
//               end when
//               y = y_last
// The output is updated after each period 1/f (0 during the first).
#include "components/Blocks/Math/period_mean.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Mean : public domains::blocks::SISO {
 public:
  Mean();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr f, x0, yGreaterOrEqualZero, t0;
  PeriodMean mean;
};

}  // namespace causeway::components::blocks
