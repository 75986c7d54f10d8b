#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Basic/ConstantPermeance.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(ConstantPermeance,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Basic.ConstantPermeance",
                   "Constant magnetic permeance: G_m*V_m = Phi");

}  // namespace causeway::components::magnetic
