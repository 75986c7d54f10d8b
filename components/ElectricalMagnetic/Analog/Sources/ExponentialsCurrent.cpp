#include "components/ElectricalMagnetic/Analog/Sources/ExponentialsCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    ExponentialsCurrent, "ElectricalMagnetic.Analog.Sources.ExponentialsCurrent",
    "Rising and falling exponential current source: iMax*(1 - exp(-t/riseTimeConst)) up to "
    "riseTime, then decaying with fallTimeConst");

}  // namespace causeway::components::electrical
