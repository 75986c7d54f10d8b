#include "components/ElectricalMagnetic/Analog/Sources/ExponentialsVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    ExponentialsVoltage, "ElectricalMagnetic.Analog.Sources.ExponentialsVoltage",
    "Rising and falling exponential voltage source: vMax*(1 - exp(-t/riseTimeConst)) up to "
    "riseTime, then decaying with fallTimeConst");

}  // namespace causeway::components::electrical
