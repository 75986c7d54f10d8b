#include "components/Mechanics/Translational/Sensors/ForceSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(ForceSensor, "Mechanics.Translational.Sensors.ForceSensor",
                   "Ideal sensor of the force between two flanges: f = flange_a.f");

}  // namespace causeway::components::translational
