#include "components/ElectricalMagnetic/Analog/Basic/Gyrator.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

Gyrator::Gyrator() {
  G1 = parameter("G1", "S", 1.0, "Primary gyration conductance");
  G2 = parameter("G2", "S", 1.0, "Secondary gyration conductance");
}

void Gyrator::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(i1 == G2 * v2);
  eq.add(i2 == -G1 * v1);
}

CAUSEWAY_COMPONENT(Gyrator, "ElectricalMagnetic.Analog.Basic.Gyrator",
                   "Gyrator: i1 = G2*v2, i2 = -G1*v1");

}  // namespace causeway::components::electrical
