#include "components/Thermal/HeatTransfer/Components/HeatCapacitor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::thermal {

HeatCapacitor::HeatCapacitor() : port(connector<domains::thermal::HeatPort_a>("port")) {
  C = parameter("C", "J/K", 1.0, "Heat capacity of element (= cp*m)");
  T = variable("T", "K", {.start = 293.15, .description = "Temperature of element"});
  der_T = variable("der_T", "K/s",
                   {.start = 0.0, .description = "Time derivative of temperature (= der(T))"});
}

void HeatCapacitor::equations(model::Equations& eq) const {
  eq.add(T == port.T);
  eq.add(der_T == der(T));
  eq.add(C * der(T) == port.Q_flow);
}

CAUSEWAY_COMPONENT(HeatCapacitor, "Thermal.HeatTransfer.Components.HeatCapacitor",
                   "Lumped thermal element storing heat: C*der(T) = port.Q_flow");

}  // namespace causeway::components::thermal
