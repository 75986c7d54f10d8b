#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Basic/ConstantReluctance.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(ConstantReluctance,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Basic.ConstantReluctance",
                   "Constant magnetic reluctance: V_m = Phi*R_m");

}  // namespace causeway::components::magnetic
