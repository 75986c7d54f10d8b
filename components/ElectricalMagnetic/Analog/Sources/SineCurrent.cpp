#include "components/ElectricalMagnetic/Analog/Sources/SineCurrent.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

SineCurrent::SineCurrent() {
  I = parameter("I", "A", 1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 1.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  offset = parameter("offset", "A", 0.0, "Current offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void SineCurrent::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(i == blocks::sine_waveform(I, f, phase, offset, startTime));
}

CAUSEWAY_COMPONENT(SineCurrent, "ElectricalMagnetic.Analog.Sources.SineCurrent",
                   "Sine current source: i = offset + I*sin(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
