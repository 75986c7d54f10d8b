#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Shapes/FixedShape/Cuboid.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(Cuboid, "ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.Cuboid",
                   "Flux tube with rectangular cross-section; fixed shape; linear or non-linear "
                   "material: A = a*b, G_m = mu_0*mu_r*A/l");

}  // namespace causeway::components::magnetic
