#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Sources/ConstantMagneticFlux.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(ConstantMagneticFlux,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Sources.ConstantMagneticFlux",
                   "Source of constant magnetic flux: port_p.Phi = Phi");

}  // namespace causeway::components::magnetic
