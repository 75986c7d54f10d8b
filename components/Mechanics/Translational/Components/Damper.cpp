#include "components/Mechanics/Translational/Components/Damper.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Damper, "Mechanics.Translational.Components.Damper",
                   "Linear 1D translational damper: f = d*v_rel");

}  // namespace causeway::components::translational
