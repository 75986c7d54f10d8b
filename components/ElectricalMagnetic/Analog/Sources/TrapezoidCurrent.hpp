#pragma once
// ElectricalMagnetic.Analog.Sources.TrapezoidCurrent: trapezoidal current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A] = 1     amplitude of trapezoid
//               rising    [s] = 0     rising duration of trapezoid
//               width     [s] = 0.5   width duration of trapezoid
//               falling   [s] = 0     falling duration of trapezoid
//               period    [s] = 1     time for one period
//               nperiod       = -1    number of periods (< 0 means infinite number of periods)
//               offset    [A] = 0     current offset
//               startTime [s] = 0     time offset
//   variables   v [V], i [A] (OnePort); T_start [s], count, count_high, count_falling,
//               count_low (discrete: Blocks.Sources.Trapezoid's, see waveforms.hpp)
//   equations   OnePort, and  i = Blocks.Sources.Trapezoid's y with amplitude = I
// The same waveform as TrapezoidVoltage and Blocks.Sources.Trapezoid
// (waveforms.hpp), so every edge is a time event.
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class TrapezoidCurrent : public TrapezoidSource {
 public:
  TrapezoidCurrent() : TrapezoidSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
