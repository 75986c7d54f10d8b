#include "components/Mechanics/Rotational/Components/Fixed.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(Fixed, "Mechanics.Rotational.Components.Fixed",
                   "Flange fixed in housing at a given angle: flange.phi = phi0");

}  // namespace causeway::components::rotational
