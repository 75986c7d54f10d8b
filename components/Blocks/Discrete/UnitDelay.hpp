#pragma once
// Blocks.Discrete.UnitDelay: unit delay block, y = u/z (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput, discrete)
//   parameters  samplePeriod [s] = 0.1   sample period of component
//               startTime [s] = 0        first sample time instant
//               y_start = 0              initial value of output signal
//   equations   when sample(startTime, samplePeriod) then y = pre(u)
//                 (stated as y = if sample(...) and not initial() then pre(u) else pre(y))
//               initial equation y = y_start
// pre(u) is the input just before the instant: fed by a ZeroOrderHold (or any
// continuous signal that changes at the instant), y is u of the previous sample.
#include "components/Blocks/Discrete/discrete_block.hpp"

namespace causeway::components::blocks {

class UnitDelay : public DiscreteSISO {
 public:
  UnitDelay() {
    y_start = parameter("y_start", "", 0.0, "Initial value of output signal");
    make_output_discrete(y_start);
  }
  void equations(model::Equations& eq) const override;

 private:
  model::Expr y_start;
};

}  // namespace causeway::components::blocks
