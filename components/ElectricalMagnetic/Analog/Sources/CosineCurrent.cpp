#include "components/ElectricalMagnetic/Analog/Sources/CosineCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(CosineCurrent, "ElectricalMagnetic.Analog.Sources.CosineCurrent",
                   "Cosine current source: i = offset + I*cos(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
