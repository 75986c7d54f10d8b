#include "components/Mechanics/Translational/Sensors/SpeedSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(SpeedSensor, "Mechanics.Translational.Sensors.SpeedSensor",
                   "Ideal sensor of the absolute flange velocity: v = der(flange.s)");

}  // namespace causeway::components::translational
