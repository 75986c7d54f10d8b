#include "components/ElectricalMagnetic/Analog/Ideal/IdealTransformer.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

IdealTransformer::IdealTransformer()
    : p1(connector<domains::electrical::PositivePin>("p1")),
      n1(connector<domains::electrical::NegativePin>("n1")),
      p2(connector<domains::electrical::PositivePin>("p2")),
      n2(connector<domains::electrical::NegativePin>("n2")) {
  n = parameter("n", "1", 1.0, "Turns ratio primary:secondary voltage");
  v1 = variable("v1", "V", {.description = "Voltage drop of port 1 (= p1.v - n1.v)"});
  i1 = variable("i1", "A", {.description = "Current flowing from pos. to neg. pin of port 1"});
  v2 = variable("v2", "V", {.description = "Voltage drop of port 2 (= p2.v - n2.v)"});
  i2 = variable("i2", "A", {.description = "Current flowing from pos. to neg. pin of port 2"});
}

void IdealTransformer::equations(model::Equations& eq) const {
  // Interfaces.TwoPort
  eq.add(v1 == p1.v - n1.v);
  eq.add(v2 == p2.v - n2.v);
  eq.add(0.0 == p1.i + n1.i);
  eq.add(0.0 == p2.i + n2.i);
  eq.add(i1 == p1.i);
  eq.add(i2 == p2.i);
  // considerMagnetization = false
  eq.add(v1 == n * v2);
  eq.add(i2 == -n * i1);
}

CAUSEWAY_COMPONENT(IdealTransformer, "ElectricalMagnetic.Analog.Ideal.IdealTransformer",
                   "Ideal transformer without magnetization: v1 = n*v2, i2 = -n*i1");

}  // namespace causeway::components::electrical
