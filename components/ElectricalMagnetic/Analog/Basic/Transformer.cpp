#include "components/ElectricalMagnetic/Analog/Basic/Transformer.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

Transformer::Transformer() {
  L1 = parameter("L1", "H", 1.0, "Primary inductance");
  L2 = parameter("L2", "H", 1.0, "Secondary inductance");
  M = parameter("M", "H", 1.0, "Coupling inductance");
  dv = variable("dv", "V",
                {.description = "Difference between voltage drop over primary inductor and voltage "
                                "drop over secondary inductor"});
  find_variable("i1")->start = 0.0;  // MSL: extends TwoPort(i1(start=0), i2(start=0))
  find_variable("i2")->start = 0.0;
}

void Transformer::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(v1 == L1 * der(i1) + M * der(i2));
  eq.add(dv == (L1 - M) * der(i1) + (M - L2) * der(i2));
  eq.add(v2 == v1 - dv);
}

CAUSEWAY_COMPONENT(
    Transformer, "ElectricalMagnetic.Analog.Basic.Transformer",
    "Transformer with two ports: v1 = L1*der(i1) + M*der(i2), v2 = M*der(i1) + L2*der(i2)");

}  // namespace causeway::components::electrical
