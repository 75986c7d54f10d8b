#include "components/ElectricalMagnetic/Analog/Ideal/Idle.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(Idle, "ElectricalMagnetic.Analog.Ideal.Idle",
                   "Idle branch: i = 0, no current between the pins");

}  // namespace causeway::components::electrical
