#pragma once
// Blocks.Sources.Pulse: generate pulse signal of type Real (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  amplitude = 1       amplitude of pulse
//               width = 50          width of pulse in % of period
//               period [s] = 1      time for one period
//               nperiod = -1        number of periods (< 0 means infinite number of periods)
//               offset = 0          offset of output signals
//               startTime [s] = 0   output = offset for time < startTime
//   variables   T_start [s] (discrete, start startTime)  start time of current period
//   equations   when sample(startTime, period) then T_start = time
//                 (stated as T_start = if sample(...) then time else pre(T_start))
//               y = offset + (if time < startTime or the nperiod periods are over then 0
//                             else if time < T_start + period*width/100 then amplitude else 0)
// MSL counts the periods in an Integer `count`; here the current period's
// number is (T_start - startTime)/period, so the nperiod test needs no counter.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Pulse : public domains::blocks::SO {
 public:
  Pulse();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr amplitude, width, period, nperiod, offset, startTime, T_start;
};

}  // namespace causeway::components::blocks
