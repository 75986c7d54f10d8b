#include "components/ElectricalMagnetic/Analog/Sources/PulseVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(PulseVoltage, "ElectricalMagnetic.Analog.Sources.PulseVoltage",
                   "Pulse voltage source: offset + V during width % of each period from startTime");

}  // namespace causeway::components::electrical
