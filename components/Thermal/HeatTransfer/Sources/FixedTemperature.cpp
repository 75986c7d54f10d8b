#include "components/Thermal/HeatTransfer/Sources/FixedTemperature.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::thermal {

CAUSEWAY_COMPONENT(FixedTemperature, "Thermal.HeatTransfer.Sources.FixedTemperature",
                   "Fixed temperature boundary condition in Kelvin: port.T = T");

}  // namespace causeway::components::thermal
