#include "components/Mechanics/Rotational/Components/IdealRollingWheel.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(IdealRollingWheel, "Mechanics.Rotational.Components.IdealRollingWheel",
                   "Ideal rolling wheel without inertia: flangeT.s = radius*flangeR.phi");

}  // namespace causeway::components::rotational
