#include "components/Mechanics/Translational/Sensors/PowerSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(
    PowerSensor, "Mechanics.Translational.Sensors.PowerSensor",
    "Ideal sensor of the power through a flange pair: power = flange_a.f*der(flange_a.s)");

}  // namespace causeway::components::translational
