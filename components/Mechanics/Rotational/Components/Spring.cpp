#include "components/Mechanics/Rotational/Components/Spring.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(Spring, "Mechanics.Rotational.Components.Spring",
                   "Linear 1D rotational spring: tau = c*(phi_rel - phi_rel0)");

}  // namespace causeway::components::rotational
