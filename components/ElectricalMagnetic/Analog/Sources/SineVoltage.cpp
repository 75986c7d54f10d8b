#include "components/ElectricalMagnetic/Analog/Sources/SineVoltage.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

SineVoltage::SineVoltage() {
  V = parameter("V", "V", 1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 1.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  offset = parameter("offset", "V", 0.0, "Voltage offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void SineVoltage::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(v == blocks::sine_waveform(V, f, phase, offset, startTime));
}

CAUSEWAY_COMPONENT(SineVoltage, "ElectricalMagnetic.Analog.Sources.SineVoltage",
                   "Sine voltage source: v = offset + V*sin(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
