#pragma once
// Blocks.Nonlinear.FixedDelay: delay a signal by a fixed time (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  delayTime [s] = 1   delay time of output with respect to input
//   equations   y = delay(u, delayTime)
// Before startTime + delayTime the output is u at the start time (Modelica's
// delay()). The input's history is recorded at the solver's steps
// (compile/delay_lines.hpp); steps are kept shorter than delayTime.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class FixedDelay : public domains::blocks::SISO {
 public:
  FixedDelay() {
    delayTime = parameter("delayTime", "s", 1.0, "Delay time of output with respect to input signal");
  }
  void equations(model::Equations& eq) const override { eq.add(y == symbolic::delay(u, delayTime)); }

 private:
  model::Expr delayTime;
};

}  // namespace causeway::components::blocks
