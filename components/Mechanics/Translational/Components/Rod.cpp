#include "components/Mechanics/Translational/Components/Rod.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Rod, "Mechanics.Translational.Components.Rod",
                   "Rod without inertia: flange_b.s = flange_a.s + L, 0 = flange_a.f + flange_b.f");

}  // namespace causeway::components::translational
