#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Sources/ConstantMagneticPotentialDifference.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(
    ConstantMagneticPotentialDifference,
    "ElectricalMagnetic.Magnetic.FluxTubes.Sources.ConstantMagneticPotentialDifference",
    "Constant magnetomotive force: port_p.V_m - port_n.V_m = V_m");

}  // namespace causeway::components::magnetic
