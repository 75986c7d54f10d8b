#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Basic/Ground.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

CAUSEWAY_COMPONENT(Ground, "ElectricalMagnetic.Magnetic.FluxTubes.Basic.Ground",
                   "Zero magnetic potential: port.V_m = 0");

}  // namespace causeway::components::magnetic
