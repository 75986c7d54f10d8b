#include "components/Mechanics/Rotational/Sensors/SpeedSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(SpeedSensor, "Mechanics.Rotational.Sensors.SpeedSensor",
                   "Ideal sensor of the absolute angular velocity: w = der(flange.phi)");

}  // namespace causeway::components::rotational
