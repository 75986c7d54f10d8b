#pragma once
// Blocks.Math.RootMeanSquare: calculate root mean square over period 1/f (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  f [Hz] = 50   base frequency
//               x0 = 0        start value of integrator state
//               t0 [s] = 0    start time of simulation (see period_mean.hpp)
//   variables   x (integrator state of u^2, start x0, fixed), y_last (discrete, start 0)
//   equations   MSL's Mean(yGreaterOrEqualZero = true) of u*u followed by Sqrt:
//               der(x) = u*u
//               when sample(t0 + 1/f, 1/f) then
//                 y_last = max(0.0, f*pre(x)); reinit(x, 0);
//               end when
//               y = sqrt(y_last)
// MSL's sub-blocks (product, mean, sqrt1) are written out here.
#include "components/Blocks/Math/period_mean.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class RootMeanSquare : public domains::blocks::SISO {
 public:
  RootMeanSquare();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr f, x0, t0;
  PeriodMean mean;
};

}  // namespace causeway::components::blocks
