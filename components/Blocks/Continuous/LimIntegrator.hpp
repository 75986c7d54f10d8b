#pragma once
// Blocks.Continuous.LimIntegrator: integrator with limited value of the
// output (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start)
//   parameters  k        = 1              integrator gain
//               outMax   = 1              upper limit of the output
//               outMin   = -outMax        lower limit of the output
//               initType = InitialState   NoInit, SteadyState, InitialState, InitialOutput
//               y_start  = 0              initial or guess value of output (in outMin .. outMax)
//               strict   = false          true: limits with noEvent(..)
//   equations   der(y) = if y < outMin and k*u < 0 or y > outMax and k*u > 0
//                        then 0 else k*u
//   initial     SteadyState: der(y) = 0;  InitialState or InitialOutput: y = y_start
// MSL's use_reset, use_set and the deprecated limitsAtInit are not offered.
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class LimIntegrator : public InitializedBlock<domains::blocks::SISO> {
 public:
  LimIntegrator();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, outMax, outMin, y_start, strict;
};

}  // namespace causeway::components::blocks
