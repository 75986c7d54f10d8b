#include "components/Mechanics/Rotational/Components/IdealGearR2T.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(
    IdealGearR2T, "Mechanics.Rotational.Components.IdealGearR2T",
    "Gearbox transforming rotational into translational motion: flangeR.phi = ratio*flangeT.s");

}  // namespace causeway::components::rotational
