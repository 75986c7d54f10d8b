#include "components/ElectricalMagnetic/Analog/Sources/StepVoltage.hpp"

#include "components/Blocks/Sources/waveforms.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

StepVoltage::StepVoltage() {
  V = parameter("V", "V", 1.0, "Height of step");
  offset = parameter("offset", "V", 0.0, "Voltage offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void StepVoltage::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(v == blocks::step_waveform(V, offset, startTime));
}

CAUSEWAY_COMPONENT(StepVoltage, "ElectricalMagnetic.Analog.Sources.StepVoltage",
                   "Step voltage source: v = offset, then offset + V from startTime on");

}  // namespace causeway::components::electrical
