#include "components/ElectricalMagnetic/Analog/Sources/SawToothCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(
    SawToothCurrent, "ElectricalMagnetic.Analog.Sources.SawToothCurrent",
    "Saw tooth current source: offset + I*(time - T_start)/period, rising from 0 to I each "
    "period from startTime on");

}  // namespace causeway::components::electrical
