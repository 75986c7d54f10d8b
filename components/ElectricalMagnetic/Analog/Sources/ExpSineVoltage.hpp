#pragma once
// ElectricalMagnetic.Analog.Sources.ExpSineVoltage: exponentially damped sine voltage source
// (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V         [V]   = 1   amplitude of the sine wave
//               f         [Hz]  = 2   frequency of the sine wave
//               phase     [rad] = 0   phase of the sine wave
//               damping   [1/s] = 1   damping coefficient of the sine wave
//               offset    [V]   = 0   voltage offset
//               startTime [s]   = 0   time the wave starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               v = offset + (if time < startTime then 0
//                             else V*exp(-(time - startTime)*damping)
//                                  *sin(2*pi*f*(time - startTime) + phase))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class ExpSineVoltage : public ExpSineSource {
 public:
  ExpSineVoltage() : ExpSineSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
