#pragma once
// Blocks.Discrete.TriggeredSampler: triggered sampling of continuous signals (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput, discrete), trigger (BooleanInput)
//   parameters  y_start = 0   initial value of output signal
//   equations   when trigger then y = u
//               stated as  y = if edge(trigger) and not initial() then u else pre(y)
//               initial equation y = y_start
// The engine solves the discrete equations of an event together before it
// updates pre(), so edge() of a trigger that is true only at an instant
// (Blocks.Sources.SampleTrigger) fires once there.
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class TriggeredSampler : public domains::blocks::SISO {
 public:
  TriggeredSampler();
  void equations(model::Equations& eq) const override;

 private:
  domains::blocks::BooleanInput& trigger;
  model::Expr y_start;
};

}  // namespace causeway::components::blocks
