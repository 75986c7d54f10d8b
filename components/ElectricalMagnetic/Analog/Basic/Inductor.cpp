#include "components/ElectricalMagnetic/Analog/Basic/Inductor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(Inductor, "ElectricalMagnetic.Analog.Basic.Inductor",
                   "Ideal linear electrical inductor: L*der(i) = v");

}  // namespace causeway::components::electrical
