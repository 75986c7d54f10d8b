#include "components/Thermal/HeatTransfer/Components/ThermalConductor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::thermal {

CAUSEWAY_COMPONENT(ThermalConductor, "Thermal.HeatTransfer.Components.ThermalConductor",
                   "Lumped thermal element transporting heat without storing it: Q_flow = G*dT");

}  // namespace causeway::components::thermal
