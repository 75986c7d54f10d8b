#include "components/Thermal/HeatTransfer/Celsius/TemperatureSensor.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal::celsius {

TemperatureSensor::TemperatureSensor() : port(connector<domains::thermal::HeatPort_a>("port")) {
  auto& output = connector<domains::blocks::RealOutput>("T");
  model::Variable* value = output.find_variable("");
  value->unit = "degC";
  value->description = "Absolute temperature in degree Celsius as output signal";
  T = output.value;
}

void TemperatureSensor::equations(model::Equations& eq) const {
  eq.add(T == port.T - kZeroCelsius);
  eq.add(port.Q_flow == 0.0);
}

CAUSEWAY_COMPONENT(
    TemperatureSensor, "Thermal.HeatTransfer.Celsius.TemperatureSensor",
    "Absolute temperature sensor in degree Celsius: T = port.T - 273.15, no heat flow");

}  // namespace causeway::components::thermal::celsius
