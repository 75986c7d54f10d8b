#include "components/ElectricalMagnetic/Analog/Sources/SignalCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

SignalCurrent::SignalCurrent()
    : p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")),
      i(connector<domains::blocks::RealInput>("i")) {
  v = variable("v", "V", {.description = "Voltage drop from p to n"});
}

void SignalCurrent::equations(model::Equations& eq) const {
  eq.add(i.value == p.i);
  eq.add(0.0 == p.i + n.i);
  eq.add(v == p.v - n.v);
}

CAUSEWAY_COMPONENT(SignalCurrent, "ElectricalMagnetic.Analog.Sources.SignalCurrent",
                   "Generic current source: the current is the input signal i");

}  // namespace causeway::components::electrical
