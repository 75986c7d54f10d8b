#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

TwoPort::TwoPort()
    : p1(connector<domains::electrical::PositivePin>("p1")),
      n1(connector<domains::electrical::NegativePin>("n1")),
      p2(connector<domains::electrical::PositivePin>("p2")),
      n2(connector<domains::electrical::NegativePin>("n2")) {
  v1 = variable("v1", "V", {.description = "Voltage drop of port 1 (= p1.v - n1.v)"});
  v2 = variable("v2", "V", {.description = "Voltage drop of port 2 (= p2.v - n2.v)"});
  i1 = variable("i1", "A", {.description = "Current flowing from pos. to neg. pin of port 1"});
  i2 = variable("i2", "A", {.description = "Current flowing from pos. to neg. pin of port 2"});
}

void TwoPort::equations(model::Equations& eq) const {
  eq.add(v1 == p1.v - n1.v);
  eq.add(v2 == p2.v - n2.v);
  eq.add(i1 == p1.i);
  eq.add(i2 == p2.i);
  eq.add(0.0 == p1.i + n1.i);
  eq.add(0.0 == p2.i + n2.i);
}

CAUSEWAY_PARTIAL(TwoPort, "ElectricalMagnetic.Analog.Interfaces.TwoPort",
                 "Two electrical ports: v1 = p1.v - n1.v, i1 = p1.i, v2 = p2.v - n2.v, i2 = p2.i, "
                 "p1.i + n1.i = 0, p2.i + n2.i = 0");

}  // namespace causeway::components::electrical
