#pragma once
// ElectricalMagnetic.Analog.Sources.RampCurrent: ramp current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A] = 1   height of the ramp
//               duration  [s] = 2   duration of the ramp (> 0)
//               offset    [A] = 0   current offset
//               startTime [s] = 0   time the ramp starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0
//                             else if time < startTime + duration
//                             then (time - startTime)*I/duration else I)
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class RampCurrent : public RampSource {
 public:
  RampCurrent() : RampSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
