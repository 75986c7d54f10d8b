#pragma once
// ElectricalMagnetic.Analog.Sources.CosineCurrent: cosine current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A]   = 1   amplitude of the cosine wave
//               phase     [rad] = 0   phase of the cosine wave
//               f         [Hz]  = 1   frequency of the cosine wave
//               offset    [A]   = 0   current offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0
//                             else I*cos(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class CosineCurrent : public CosineSource {
 public:
  CosineCurrent() : CosineSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
