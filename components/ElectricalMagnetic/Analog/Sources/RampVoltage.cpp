#include "components/ElectricalMagnetic/Analog/Sources/RampVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(RampVoltage, "ElectricalMagnetic.Analog.Sources.RampVoltage",
                   "Ramp voltage source: offset, rising by V over duration from startTime");

}  // namespace causeway::components::electrical
