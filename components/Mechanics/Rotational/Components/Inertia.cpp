#include "components/Mechanics/Rotational/Components/Inertia.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(Inertia, "Mechanics.Rotational.Components.Inertia",
                   "1D-rotational component with inertia: J*der(w) = flange_a.tau + flange_b.tau");

}  // namespace causeway::components::rotational
