#include "components/Thermal/HeatTransfer/Sensors/RelTemperatureSensor.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

RelTemperatureSensor::RelTemperatureSensor()
    : port_a(connector<domains::thermal::HeatPort_a>("port_a")),
      port_b(connector<domains::thermal::HeatPort_b>("port_b")) {
  auto& output = connector<domains::blocks::RealOutput>("T_rel");
  model::Variable* value = output.find_variable("");
  value->unit = "K";
  value->description = "Relative temperature (= port_a.T - port_b.T) as output signal";
  T_rel = output.value;
}

void RelTemperatureSensor::equations(model::Equations& eq) const {
  eq.add(T_rel == port_a.T - port_b.T);
  eq.add(port_a.Q_flow == 0.0);
  eq.add(port_b.Q_flow == 0.0);
}

CAUSEWAY_COMPONENT(RelTemperatureSensor, "Thermal.HeatTransfer.Sensors.RelTemperatureSensor",
                   "Relative temperature sensor: T_rel = port_a.T - port_b.T, no heat flow");

}  // namespace causeway::components::thermal
