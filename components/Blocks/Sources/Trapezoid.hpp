#pragma once
// Blocks.Sources.Trapezoid: generate trapezoidal signal of type Real (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  amplitude     = 1     amplitude of trapezoid
//               rising    [s] = 0     rising duration of trapezoid
//               width     [s] = 0.5   width duration of trapezoid
//               falling   [s] = 0     falling duration of trapezoid
//               period    [s] = 1     time for one period
//               nperiod       = -1    number of periods (< 0 means infinite number of periods)
//               offset        = 0     offset of output signal
//               startTime [s] = 0     output = offset for time < startTime
//   variables   T_start [s], count (MSL); count_high, count_falling, count_low
//               (discrete, see waveforms.hpp)
//   equations   when sample(startTime, period) then count = pre(count) + 1; T_start = time
//               when sample(startTime + T_edge, period) then (edge count) = pre(...) + 1
//                 for T_edge = T_rising, T_width, T_falling (one clock per edge)
//               y = offset + (if time < startTime or nperiod == 0
//                               or (nperiod > 0 and count >= nperiod) then 0
//                             else if rising phase then amplitude*(time - T_start)/rising
//                             else if width phase then amplitude
//                             else if falling phase
//                               then amplitude*(T_start + T_falling - time)/falling
//                             else 0)
//               T_rising = rising, T_width = T_rising + width, T_falling = T_width + falling
// Every edge is a time event (MSL locates them from time < T_start + ...).
#include "components/Blocks/Sources/waveforms.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Trapezoid : public domains::blocks::SO {
 public:
  Trapezoid();
  void equations(model::Equations& eq) const override;

 private:
  TrapezoidWaveform waveform;
};

}  // namespace causeway::components::blocks
