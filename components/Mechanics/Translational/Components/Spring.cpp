#include "components/Mechanics/Translational/Components/Spring.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Spring, "Mechanics.Translational.Components.Spring",
                   "Linear 1D translational spring: f = c*(s_rel - s_rel0)");

}  // namespace causeway::components::translational
