#include "components/Mechanics/Translational/Sensors/PositionSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(PositionSensor, "Mechanics.Translational.Sensors.PositionSensor",
                   "Ideal sensor of the absolute flange position: s = flange.s");

}  // namespace causeway::components::translational
