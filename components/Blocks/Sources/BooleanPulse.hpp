#pragma once
// Blocks.Sources.BooleanPulse: generate pulse signal of type Boolean (MSL 4.0).
//   connectors  y (BooleanOutput)
//   parameters  width = 50          width of pulse in % of period
//               period [s] = 1      time for one period
//               startTime [s] = 0   time instant of first pulse
//   variables   pulseStart [s] (discrete, start startTime)  start time of the current pulse
//   equations   when sample(startTime, period) then pulseStart = time
//                 (stated as pulseStart = if sample(...) then time else pre(pulseStart))
//               y = time >= pulseStart and time < pulseStart + period*width/100
#include "components/Blocks/Sources/boolean_source.hpp"

namespace causeway::components::blocks {

class BooleanPulse : public BooleanSource {
 public:
  BooleanPulse();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr width, period, startTime, pulseStart;
};

}  // namespace causeway::components::blocks
