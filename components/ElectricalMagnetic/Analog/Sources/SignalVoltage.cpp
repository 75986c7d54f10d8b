#include "components/ElectricalMagnetic/Analog/Sources/SignalVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

SignalVoltage::SignalVoltage()
    : p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")),
      v(connector<domains::blocks::RealInput>("v")) {
  i = variable("i", "A", {.description = "Current flowing from p through the source to n"});
}

void SignalVoltage::equations(model::Equations& eq) const {
  eq.add(v.value == p.v - n.v);
  eq.add(0.0 == p.i + n.i);
  eq.add(i == p.i);
}

CAUSEWAY_COMPONENT(SignalVoltage, "ElectricalMagnetic.Analog.Sources.SignalVoltage",
                   "Generic voltage source: the voltage is the input signal v");

}  // namespace causeway::components::electrical
