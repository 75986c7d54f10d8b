#include "components/Mechanics/Translational/Components/Fixed.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Fixed, "Mechanics.Translational.Components.Fixed",
                   "Fixed flange: flange.s = s0");

}  // namespace causeway::components::translational
