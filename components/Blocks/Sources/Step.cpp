#include "components/Blocks/Sources/Step.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Step::Step() {
  height = parameter("height", "", 1.0, "Height of step");
  offset = parameter("offset", "", 0.0, "Offset of output signal y");
  startTime = parameter("startTime", "s", 0.0, "Output y = offset for time < startTime");
}

void Step::equations(model::Equations& eq) const {
  eq.add(y == step_waveform(height, offset, startTime));
}

CAUSEWAY_COMPONENT(Step, "Blocks.Sources.Step",
                   "Generate a step signal: y = offset, then offset + height from startTime on");

}  // namespace causeway::components::blocks
