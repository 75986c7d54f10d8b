#include "components/ElectricalMagnetic/Analog/Sources/ExpSineCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    ExpSineCurrent, "ElectricalMagnetic.Analog.Sources.ExpSineCurrent",
    "Exponentially damped sine current source: i = offset + I*exp(-damping*t)*sin(2*pi*f*t + "
    "phase), t = time - startTime");

}  // namespace causeway::components::electrical
