#include "components/Mechanics/Rotational/Components/Damper.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(Damper, "Mechanics.Rotational.Components.Damper",
                   "Linear 1D rotational damper: tau = d*w_rel");

}  // namespace causeway::components::rotational
