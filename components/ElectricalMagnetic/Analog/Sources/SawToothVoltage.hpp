#pragma once
// ElectricalMagnetic.Analog.Sources.SawToothVoltage: saw tooth voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V] = 1   amplitude of the saw tooth
//               period    [s] = 1   time for one period (> 0)
//               offset    [V] = 0   voltage offset
//               startTime [s] = 0   time the first tooth starts
//   variables   v [V], i [A] (OnePort); T_start [s] (discrete, start startTime):
//               start time of the current period
//   equations   OnePort, and
//               when sample(startTime, period) then T_start = time
//               v = offset + (if time < startTime then 0 else V*(time - T_start)/period)
// The falling edges are sample() instants, time events hit exactly (MSL's
// Blocks.Sources.SawTooth gets the same instants from its integer(...) when).
// T_start starts at startTime, so startTime must be later than the
// experiment's start minus one period (MSL's initial algorithm would find the
// period a start even earlier falls in).
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class SawToothVoltage : public SawToothSource {
 public:
  SawToothVoltage() : SawToothSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
