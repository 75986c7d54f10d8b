#include "components/ElectricalMagnetic/Analog/Sources/RampCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(RampCurrent, "ElectricalMagnetic.Analog.Sources.RampCurrent",
                   "Ramp current source: offset, rising by I over duration from startTime");

}  // namespace causeway::components::electrical
