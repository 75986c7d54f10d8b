#include "components/Thermal/HeatTransfer/Components/ThermalResistor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::thermal {

CAUSEWAY_COMPONENT(ThermalResistor, "Thermal.HeatTransfer.Components.ThermalResistor",
                   "Lumped thermal element transporting heat without storing it: dT = R*Q_flow");

}  // namespace causeway::components::thermal
