#include "components/Mechanics/Translational/Components/Mass.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Mass, "Mechanics.Translational.Components.Mass",
                   "Sliding mass with inertia: m*der(v) = flange_a.f + flange_b.f");

}  // namespace causeway::components::translational
