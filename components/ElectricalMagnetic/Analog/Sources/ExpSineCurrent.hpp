#pragma once
// ElectricalMagnetic.Analog.Sources.ExpSineCurrent: exponentially damped sine current source
// (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A]   = 1   amplitude of the sine wave
//               f         [Hz]  = 2   frequency of the sine wave
//               phase     [rad] = 0   phase of the sine wave
//               damping   [1/s] = 1   damping coefficient of the sine wave
//               offset    [A]   = 0   current offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = offset + (if time < startTime then 0
//                             else I*exp(-(time - startTime)*damping)
//                                  *sin(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class ExpSineCurrent : public ExpSineSource {
 public:
  ExpSineCurrent() : ExpSineSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
