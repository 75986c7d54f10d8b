#pragma once
// ElectricalMagnetic.Analog.Sources.StepVoltage: step voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V] = 1   height of the step
//               offset    [V] = 0   voltage offset
//               startTime [s] = 0   time of the step
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               v = offset + (if time < startTime then 0 else V)
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class StepVoltage : public StepSource {
 public:
  StepVoltage() : StepSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
