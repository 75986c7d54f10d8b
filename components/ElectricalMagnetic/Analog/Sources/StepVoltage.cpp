#include "components/ElectricalMagnetic/Analog/Sources/StepVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(StepVoltage, "ElectricalMagnetic.Analog.Sources.StepVoltage",
                   "Step voltage source: v = offset, then offset + V from startTime on");

}  // namespace causeway::components::electrical
