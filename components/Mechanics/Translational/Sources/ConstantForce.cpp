#include "components/Mechanics/Translational/Sources/ConstantForce.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(ConstantForce, "Mechanics.Translational.Sources.ConstantForce",
                   "Constant force, not dependent on speed: flange.f = -f_constant");

}  // namespace causeway::components::translational
