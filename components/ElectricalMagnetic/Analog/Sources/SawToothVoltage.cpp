#include "components/ElectricalMagnetic/Analog/Sources/SawToothVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    SawToothVoltage, "ElectricalMagnetic.Analog.Sources.SawToothVoltage",
    "Saw tooth voltage source: offset + V*(time - T_start)/period, rising from 0 to V each "
    "period from startTime on");

}  // namespace causeway::components::electrical
