#pragma once
// Blocks.Continuous.Integrator: output the integral of the input signal (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start)
//   parameters  k        = 1              integrator gain
//               initType = InitialState   NoInit, SteadyState, InitialState, InitialOutput
//               y_start  = 0              initial or guess value of output (= state)
//   equations   der(y) = k*u
//   initial     SteadyState: der(y) = 0;  InitialState or InitialOutput: y = y_start
// MSL's use_reset and use_set are not offered.
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Integrator : public InitializedBlock<domains::blocks::SISO> {
 public:
  Integrator();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, y_start;
};

}  // namespace causeway::components::blocks
