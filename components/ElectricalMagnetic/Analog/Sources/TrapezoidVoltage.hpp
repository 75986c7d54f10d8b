#pragma once
// ElectricalMagnetic.Analog.Sources.TrapezoidVoltage: trapezoidal voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V] = 1     amplitude of trapezoid
//               rising    [s] = 0     rising duration of trapezoid
//               width     [s] = 0.5   width duration of trapezoid
//               falling   [s] = 0     falling duration of trapezoid
//               period    [s] = 1     time for one period
//               nperiod       = -1    number of periods (< 0 means infinite number of periods)
//               offset    [V] = 0     voltage offset
//               startTime [s] = 0     time offset
//   variables   v [V], i [A] (OnePort); T_start [s], count, count_high, count_falling,
//               count_low (discrete: Blocks.Sources.Trapezoid's, see waveforms.hpp)
//   equations   OnePort, and  v = Blocks.Sources.Trapezoid's y with amplitude = V
// MSL drives its VoltageSource with a Blocks.Sources.Trapezoid signalSource;
// here both share one waveform (waveforms.hpp), so every edge is a time event.
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class TrapezoidVoltage : public TrapezoidSource {
 public:
  TrapezoidVoltage() : TrapezoidSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
