#include "components/Blocks/Sources/Sine.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Sine::Sine() {
  amplitude = parameter("amplitude", "", 1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 1.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  offset = parameter("offset", "", 0.0, "Offset of output signal y");
  startTime = parameter("startTime", "s", 0.0, "Output y = offset for time < startTime");
}

void Sine::equations(model::Equations& eq) const {
  eq.add(y == sine_waveform(amplitude, f, phase, offset, startTime));
}

CAUSEWAY_COMPONENT(
    Sine, "Blocks.Sources.Sine",
    "Generate a sine signal: y = offset + amplitude*sin(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::blocks
