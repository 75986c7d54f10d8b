#include "components/ElectricalMagnetic/Analog/Sources/CosineVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(CosineVoltage, "ElectricalMagnetic.Analog.Sources.CosineVoltage",
                   "Cosine voltage source: v = offset + V*cos(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
