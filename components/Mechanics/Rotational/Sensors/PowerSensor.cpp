#include "components/Mechanics/Rotational/Sensors/PowerSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(
    PowerSensor, "Mechanics.Rotational.Sensors.PowerSensor",
    "Ideal sensor of the power through a flange pair: power = flange_a.tau*der(flange_a.phi)");

}  // namespace causeway::components::rotational
