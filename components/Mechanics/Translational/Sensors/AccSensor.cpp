#include "components/Mechanics/Translational/Sensors/AccSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(AccSensor, "Mechanics.Translational.Sensors.AccSensor",
                   "Ideal sensor of the absolute flange acceleration: a = der(der(flange.s))");

}  // namespace causeway::components::translational
