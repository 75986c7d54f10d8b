#include "components/ElectricalMagnetic/Analog/Sources/ExpSineVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    ExpSineVoltage, "ElectricalMagnetic.Analog.Sources.ExpSineVoltage",
    "Exponentially damped sine voltage source: v = offset + V*exp(-damping*t)*sin(2*pi*f*t + "
    "phase), t = time - startTime");

}  // namespace causeway::components::electrical
