#include "components/ElectricalMagnetic/Analog/Sources/ConstantVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(ConstantVoltage, "ElectricalMagnetic.Analog.Sources.ConstantVoltage",
                   "Source for constant voltage: v = V");

}  // namespace causeway::components::electrical
