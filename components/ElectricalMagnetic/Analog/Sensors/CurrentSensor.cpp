#include "components/ElectricalMagnetic/Analog/Sensors/CurrentSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CurrentSensor::CurrentSensor()
    : p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")) {
  auto& output = connector<domains::blocks::RealOutput>("i");
  model::Variable* value = output.find_variable("");
  value->unit = "A";
  value->description = "Current in the branch from p to n as output signal";
  i = output.value;
}

void CurrentSensor::equations(model::Equations& eq) const {
  eq.add(p.v == n.v);
  eq.add(0.0 == p.i + n.i);
  eq.add(i == p.i);
}

CAUSEWAY_COMPONENT(CurrentSensor, "ElectricalMagnetic.Analog.Sensors.CurrentSensor",
                   "Ideal ammeter: output i = p.i, no voltage across it");

}  // namespace causeway::components::electrical
