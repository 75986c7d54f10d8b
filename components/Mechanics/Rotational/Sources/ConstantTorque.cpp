#include "components/Mechanics/Rotational/Sources/ConstantTorque.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(ConstantTorque, "Mechanics.Rotational.Sources.ConstantTorque",
                   "Constant torque, not dependent on speed: flange.tau = -tau_constant");

}  // namespace causeway::components::rotational
