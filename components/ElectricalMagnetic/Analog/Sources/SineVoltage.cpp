#include "components/ElectricalMagnetic/Analog/Sources/SineVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(SineVoltage, "ElectricalMagnetic.Analog.Sources.SineVoltage",
                   "Sine voltage source: v = offset + V*sin(2*pi*f*(time - startTime) + phase)");

}  // namespace causeway::components::electrical
