#include "components/Mechanics/Rotational/Sources/Torque.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(Torque, "Mechanics.Rotational.Sources.Torque",
                   "Input signal acting as external torque on a flange: flange.tau = -tau");

}  // namespace causeway::components::rotational
