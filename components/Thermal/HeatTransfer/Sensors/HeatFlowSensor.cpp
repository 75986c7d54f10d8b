#include "components/Thermal/HeatTransfer/Sensors/HeatFlowSensor.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

HeatFlowSensor::HeatFlowSensor()
    : port_a(connector<domains::thermal::HeatPort_a>("port_a")),
      port_b(connector<domains::thermal::HeatPort_b>("port_b")) {
  auto& output = connector<domains::blocks::RealOutput>("Q_flow");
  model::Variable* value = output.find_variable("");
  value->unit = "W";
  value->description = "Heat flow from port_a to port_b as output signal";
  Q_flow = output.value;
}

void HeatFlowSensor::equations(model::Equations& eq) const {
  eq.add(port_a.T == port_b.T);
  eq.add(port_a.Q_flow + port_b.Q_flow == 0.0);
  eq.add(Q_flow == port_a.Q_flow);
}

CAUSEWAY_COMPONENT(HeatFlowSensor, "Thermal.HeatTransfer.Sensors.HeatFlowSensor",
                   "Heat flow rate sensor: Q_flow = port_a.Q_flow, no temperature drop");

}  // namespace causeway::components::thermal
