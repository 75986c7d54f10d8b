#include "components/Mechanics/Rotational/Sensors/TorqueSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(TorqueSensor, "Mechanics.Rotational.Sensors.TorqueSensor",
                   "Ideal sensor of the torque between two flanges: tau = flange_a.tau");

}  // namespace causeway::components::rotational
