#include "components/ElectricalMagnetic/Analog/Basic/Ground.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(Ground, "ElectricalMagnetic.Analog.Basic.Ground",
                   "Ground node: the potential at pin p is zero");

}  // namespace causeway::components::electrical
