#include "components/ElectricalMagnetic/Analog/Basic/HeatingResistor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

HeatingResistor::HeatingResistor() {
  R_ref = parameter("R_ref", "Ohm", 1.0, "Resistance at temperature T_ref");
  T_ref = parameter("T_ref", "K", 300.15, "Reference temperature");
  alpha = parameter("alpha", "1/K", 0.0,
                    "Temperature coefficient of resistance "
                    "(R = R_ref*(1 + alpha*(heatPort.T - T_ref)))");
  // A non-zero guess (MSL's R_ref start): with R = 0 and i = 0, v = R*i
  // gives a zero Jacobian row when v = R*i is solved with the heat balance.
  R = variable(
      "R", "Ohm",
      {.start = 1.0, .description = "Resistance = R_ref*(1 + alpha*(T_heatPort - T_ref))"});
  // MSL: extends ConditionalHeatPort(T = T_ref, useHeatPort = true)
  heat_.emplace(*this, T_ref, /*T_final=*/false, ConditionalHeatPort::Kind::Heating);
}

void HeatingResistor::configure(const model::ParameterEvaluator& value) {
  heat_->configure(value);
}

void HeatingResistor::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(R == R_ref * (1.0 + alpha * (heat_->T_heatPort() - T_ref)));
  eq.add(v == R * i);
  eq.add(heat_->LossPower() == v * i);
  heat_->equations(eq);
}

CAUSEWAY_COMPONENT(HeatingResistor, "ElectricalMagnetic.Analog.Basic.HeatingResistor",
                   "Temperature dependent electrical resistor heating its heat port: "
                   "v = R_ref*(1 + alpha*(heatPort.T - T_ref))*i, heatPort.Q_flow = -v*i");

}  // namespace causeway::components::electrical
