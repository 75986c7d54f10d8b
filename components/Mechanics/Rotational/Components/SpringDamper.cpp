#include "components/Mechanics/Rotational/Components/SpringDamper.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(
    SpringDamper, "Mechanics.Rotational.Components.SpringDamper",
    "Linear 1D rotational spring and damper in parallel: tau = c*(phi_rel - phi_rel0) + d*w_rel");

}  // namespace causeway::components::rotational
