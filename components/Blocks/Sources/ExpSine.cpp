#include "components/Blocks/Sources/ExpSine.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

ExpSine::ExpSine() {
  amplitude = parameter("amplitude", "", 1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 2.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  damping = parameter("damping", "1/s", 1.0, "Damping coefficient of sine wave");
}

void ExpSine::equations(model::Equations& eq) const {
  eq.add(y == expsine_waveform(amplitude, f, phase, damping, offset, startTime));
}

CAUSEWAY_COMPONENT(ExpSine, "Blocks.Sources.ExpSine",
                   "Generate an exponentially damped sine signal: "
                   "y = offset + amplitude*exp(-damping*t)*sin(2*pi*f*t + phase)");

}  // namespace causeway::components::blocks
