#pragma once
// ElectricalMagnetic.Analog.Sources.SineVoltage: sine voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V]   = 1   amplitude of the sine wave
//               f         [Hz]  = 1   frequency
//               phase     [rad] = 0   phase
//               offset    [V]   = 0   voltage offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               v = offset + (if time < startTime then 0
//                             else V*sin(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class SineVoltage : public SineSource {
 public:
  SineVoltage() : SineSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
