#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Shapes/FixedShape/HollowCylinderAxialFlux.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(
    HollowCylinderAxialFlux,
    "ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.HollowCylinderAxialFlux",
    "(Hollow) cylinder with axial flux; fixed shape; linear or non-linear material: "
    "A = pi*(r_o^2 - r_i^2), G_m = mu_0*mu_r*A/l");

}  // namespace causeway::components::magnetic
