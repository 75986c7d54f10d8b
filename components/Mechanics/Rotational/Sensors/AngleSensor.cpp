#include "components/Mechanics/Rotational/Sensors/AngleSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

CAUSEWAY_COMPONENT(AngleSensor, "Mechanics.Rotational.Sensors.AngleSensor",
                   "Ideal sensor of the absolute flange angle: phi = flange.phi");

}  // namespace causeway::components::rotational
