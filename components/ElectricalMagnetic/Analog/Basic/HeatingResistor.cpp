#include "components/ElectricalMagnetic/Analog/Basic/HeatingResistor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

HeatingResistor::HeatingResistor() : heatPort(connector<domains::thermal::HeatPort_a>("heatPort")) {
  R_ref = parameter("R_ref", "Ohm", 1.0, "Resistance at temperature T_ref");
  T_ref = parameter("T_ref", "K", 300.15, "Reference temperature");
  alpha = parameter("alpha", "1/K", 0.0,
                    "Temperature coefficient of resistance "
                    "(R = R_ref*(1 + alpha*(heatPort.T - T_ref)))");
  R = variable("R", "Ohm", {.description = "Resistance = R_ref*(1 + alpha*(T_heatPort - T_ref))"});
  LossPower =
      variable("LossPower", "W", {.description = "Loss power leaving component via heatPort"});
  T_heatPort =
      variable("T_heatPort", "K", {.start = 293.15, .description = "Temperature of heatPort"});
}

void HeatingResistor::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(R == R_ref * (1.0 + alpha * (T_heatPort - T_ref)));
  eq.add(v == R * i);
  eq.add(LossPower == v * i);
  eq.add(T_heatPort == heatPort.T);
  eq.add(heatPort.Q_flow == -LossPower);
}

CAUSEWAY_COMPONENT(HeatingResistor, "ElectricalMagnetic.Analog.Basic.HeatingResistor",
                   "Temperature dependent electrical resistor heating its heat port: "
                   "v = R_ref*(1 + alpha*(heatPort.T - T_ref))*i, heatPort.Q_flow = -v*i");

}  // namespace causeway::components::electrical
