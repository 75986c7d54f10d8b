#include "components/Mechanics/Translational/Components/SpringDamper.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(
    SpringDamper, "Mechanics.Translational.Components.SpringDamper",
    "Linear 1D translational spring and damper in parallel: f = c*(s_rel - s_rel0) + d*v_rel");

}  // namespace causeway::components::translational
