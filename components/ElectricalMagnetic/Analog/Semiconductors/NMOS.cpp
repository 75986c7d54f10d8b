#include "components/ElectricalMagnetic/Analog/Semiconductors/NMOS.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(NMOS, "ElectricalMagnetic.Analog.Semiconductors.NMOS",
                   "Simple NMOS transistor (Shichman-Hodges): id = Beta*(W + dW)/(L + dL)*"
                   "(linear or saturation law of ugst = (G.v - S.v - Vt + K2*ubs)*K5) + uds/RDS");

}  // namespace causeway::components::electrical
