#include "components/ElectricalMagnetic/Analog/Sources/StepCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(StepCurrent, "ElectricalMagnetic.Analog.Sources.StepCurrent",
                   "Step current source: i = offset, then offset + I from startTime on");

}  // namespace causeway::components::electrical
