#include "components/ElectricalMagnetic/Analog/Sources/SineCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(SineCurrent, "ElectricalMagnetic.Analog.Sources.SineCurrent",
                   "Sine current source: i = offset + I*sin(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
