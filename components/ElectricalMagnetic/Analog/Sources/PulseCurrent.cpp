#include "components/ElectricalMagnetic/Analog/Sources/PulseCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(PulseCurrent, "ElectricalMagnetic.Analog.Sources.PulseCurrent",
                   "Pulse current source: offset + I during width % of each period from startTime");

}  // namespace causeway::components::electrical
