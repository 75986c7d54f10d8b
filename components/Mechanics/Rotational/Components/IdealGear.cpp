#include "components/Mechanics/Rotational/Components/IdealGear.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(IdealGear, "Mechanics.Rotational.Components.IdealGear",
                   "Ideal gear without inertia: flange_a.phi = ratio*flange_b.phi, 0 = "
                   "ratio*flange_a.tau + flange_b.tau");

}  // namespace causeway::components::rotational
