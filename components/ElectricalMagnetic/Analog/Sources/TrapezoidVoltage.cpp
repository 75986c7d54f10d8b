#include "components/ElectricalMagnetic/Analog/Sources/TrapezoidVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(TrapezoidVoltage, "ElectricalMagnetic.Analog.Sources.TrapezoidVoltage",
                   "Trapezoidal voltage source: offset + V*trapezoid(rising, width, falling) each "
                   "period from startTime on, nperiod times");

}  // namespace causeway::components::electrical
