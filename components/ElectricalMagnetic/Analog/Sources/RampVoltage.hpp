#pragma once
// ElectricalMagnetic.Analog.Sources.RampVoltage: ramp voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V] = 1   height of the ramp
//               duration  [s] = 2   duration of the ramp (> 0)
//               offset    [V] = 0   voltage offset
//               startTime [s] = 0   time the ramp starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               v = offset + (if time < startTime then 0
//                             else if time < startTime + duration
//                             then (time - startTime)*V/duration else V)
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class RampVoltage : public RampSource {
 public:
  RampVoltage() : RampSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
