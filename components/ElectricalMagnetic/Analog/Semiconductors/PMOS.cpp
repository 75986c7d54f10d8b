#include "components/ElectricalMagnetic/Analog/Semiconductors/PMOS.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(PMOS, "ElectricalMagnetic.Analog.Semiconductors.PMOS",
                   "Simple PMOS transistor (Shichman-Hodges): the NMOS law with the polarities "
                   "reversed, Vt < 0");

}  // namespace causeway::components::electrical
