#include "components/Blocks/Sources/Ramp.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Ramp::Ramp() {
  height = parameter("height", "", 1.0, "Height of ramps");
  duration = parameter("duration", "s", 2.0, "Duration of ramp (= 0.0 gives a Step)");
}

void Ramp::equations(model::Equations& eq) const {
  eq.add(y == ramp_waveform(height, duration, offset, startTime));
}

CAUSEWAY_COMPONENT(Ramp, "Blocks.Sources.Ramp",
                   "Generate a ramp signal from offset to offset + height over duration");

}  // namespace causeway::components::blocks
