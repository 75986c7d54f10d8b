#pragma once
// ElectricalMagnetic.Analog.Sources.CosineVoltage: cosine voltage source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V]   = 1   amplitude of the cosine wave
//               phase     [rad] = 0   phase of the cosine wave
//               f         [Hz]  = 1   frequency of the cosine wave
//               offset    [V]   = 0   voltage offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               v = offset + (if time < startTime then 0
//                             else V*cos(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class CosineVoltage : public CosineSource {
 public:
  CosineVoltage() : CosineSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
