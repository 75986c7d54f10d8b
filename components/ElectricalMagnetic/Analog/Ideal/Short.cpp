#include "components/ElectricalMagnetic/Analog/Ideal/Short.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(Short, "ElectricalMagnetic.Analog.Ideal.Short",
                   "Short cut branch: v = 0, the two pins are one node");

}  // namespace causeway::components::electrical
