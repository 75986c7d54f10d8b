#include "components/ElectricalMagnetic/Analog/Sensors/VoltageSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

VoltageSensor::VoltageSensor()
    : p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")) {
  auto& output = connector<domains::blocks::RealOutput>("v");
  model::Variable* value = output.find_variable("");
  value->unit = "V";
  value->description = "Voltage between pin p and n (= p.v - n.v) as output signal";
  v = output.value;
}

void VoltageSensor::equations(model::Equations& eq) const {
  eq.add(p.i == 0.0);
  eq.add(n.i == 0.0);
  eq.add(v == p.v - n.v);
}

CAUSEWAY_COMPONENT(VoltageSensor, "ElectricalMagnetic.Analog.Sensors.VoltageSensor",
                   "Ideal voltmeter: output v = p.v - n.v, no current through it");

}  // namespace causeway::components::electrical
