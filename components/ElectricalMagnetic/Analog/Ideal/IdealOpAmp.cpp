#include "components/ElectricalMagnetic/Analog/Ideal/IdealOpAmp.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(IdealOpAmp, "ElectricalMagnetic.Analog.Ideal.IdealOpAmp",
                   "Ideal operational amplifier (norator-nullator pair): v1 = 0, i1 = 0, any v2 "
                   "and i2");

}  // namespace causeway::components::electrical
