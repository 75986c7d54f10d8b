#include "components/Thermal/HeatTransfer/Sensors/TemperatureSensor.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

TemperatureSensor::TemperatureSensor() : port(connector<domains::thermal::HeatPort_a>("port")) {
  auto& output = connector<domains::blocks::RealOutput>("T");
  model::Variable* value = output.find_variable("");
  value->unit = "K";
  value->description = "Absolute temperature as output signal";
  T = output.value;
}

void TemperatureSensor::equations(model::Equations& eq) const {
  eq.add(T == port.T);
  eq.add(port.Q_flow == 0.0);
}

CAUSEWAY_COMPONENT(TemperatureSensor, "Thermal.HeatTransfer.Sensors.TemperatureSensor",
                   "Absolute temperature sensor in Kelvin: T = port.T, no heat flow");

}  // namespace causeway::components::thermal
