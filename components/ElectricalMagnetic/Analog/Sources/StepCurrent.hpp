#pragma once
// ElectricalMagnetic.Analog.Sources.StepCurrent: step current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A] = 1   height of the step
//               offset    [A] = 0   current offset
//               startTime [s] = 0   time of the step
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0 else I)
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class StepCurrent : public StepSource {
 public:
  StepCurrent() : StepSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
