#pragma once
// ElectricalMagnetic.Analog.Sources.SineCurrent: sine current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A]   = 1   amplitude of the sine wave
//               f         [Hz]  = 1   frequency
//               phase     [rad] = 0   phase
//               offset    [A]   = 0   current offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0
//                             else I*sin(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class SineCurrent : public SineSource {
 public:
  SineCurrent() : SineSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
