#pragma once
// Blocks.Continuous.LimIntegrator: integrator with limited value of the
// output (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start, fixed)
//   parameters  k       = 1         integrator gain
//               outMax  = 1         upper limit of the output
//               outMin  = -outMax   lower limit of the output
//               y_start = 0         initial value of the output (within outMin .. outMax)
//               strict  = false     true: limits with noEvent(..)
//   equations   der(y) = if y < outMin and k*u < 0 or y > outMax and k*u > 0
//                        then 0 else k*u
//   initial     y = y_start   (MSL's default initType = InitialState)
// MSL's initType, use_reset, use_set and the deprecated limitsAtInit are not offered.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class LimIntegrator : public domains::blocks::SISO {
 public:
  LimIntegrator();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, outMax, outMin, y_start, strict;
};

}  // namespace causeway::components::blocks
