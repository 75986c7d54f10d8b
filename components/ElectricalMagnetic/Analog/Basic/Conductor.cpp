#include "components/ElectricalMagnetic/Analog/Basic/Conductor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

Conductor::Conductor() {
  G = parameter("G", "S", 1.0, "Conductance at temperature T_ref");
  T_ref = parameter("T_ref", "K", 300.15, "Reference temperature");
  alpha =
      parameter("alpha", "1/K", 0.0,
                "Temperature coefficient of conductance (G_actual = G/(1 + alpha*(T - T_ref)))");
  T = add_parameter("T", "K", T_ref, "Fixed device temperature").expr();
  G_actual =
      variable("G_actual", "S", {.description = "Actual conductance = G/(1 + alpha*(T - T_ref))"});
  LossPower = variable("LossPower", "W", {.description = "Loss power dissipated as heat"});
}

void Conductor::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(G_actual == G / (1.0 + alpha * (T - T_ref)));
  eq.add(i == G_actual * v);
  eq.add(LossPower == v * i);
}

CAUSEWAY_COMPONENT(Conductor, "ElectricalMagnetic.Analog.Basic.Conductor",
                   "Ideal linear electrical conductor: i = G/(1 + alpha*(T - T_ref))*v");

}  // namespace causeway::components::electrical
