#include "components/ElectricalMagnetic/Analog/Sources/StepCurrent.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

StepCurrent::StepCurrent() {
  I = parameter("I", "A", 1.0, "Height of step");
  offset = parameter("offset", "A", 0.0, "Current offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void StepCurrent::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(i == blocks::step_waveform(I, offset, startTime));
}

CAUSEWAY_COMPONENT(StepCurrent, "ElectricalMagnetic.Analog.Sources.StepCurrent",
                   "Step current source: i = offset, then offset + I from startTime on");

}  // namespace causeway::components::electrical
