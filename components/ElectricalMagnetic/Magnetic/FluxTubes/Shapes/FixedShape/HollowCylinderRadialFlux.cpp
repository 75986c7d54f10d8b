#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Shapes/FixedShape/HollowCylinderRadialFlux.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(
    HollowCylinderRadialFlux,
    "ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.HollowCylinderRadialFlux",
    "Hollow cylinder with radial flux; fixed shape; linear or non-linear material: "
    "A = l*pi*(r_o + r_i), G_m = 2*pi*mu_0*mu_r*l/log(r_o/r_i)");

}  // namespace causeway::components::magnetic
