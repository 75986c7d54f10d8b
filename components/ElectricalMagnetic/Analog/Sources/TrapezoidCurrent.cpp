#include "components/ElectricalMagnetic/Analog/Sources/TrapezoidCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(TrapezoidCurrent, "ElectricalMagnetic.Analog.Sources.TrapezoidCurrent",
                   "Trapezoidal current source: offset + I*trapezoid(rising, width, falling) each "
                   "period from startTime on, nperiod times");

}  // namespace causeway::components::electrical
