#include "components/ElectricalMagnetic/Analog/Basic/Capacitor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(Capacitor, "ElectricalMagnetic.Analog.Basic.Capacitor",
                   "Ideal linear electrical capacitor: C*der(v) = i");

}  // namespace causeway::components::electrical
