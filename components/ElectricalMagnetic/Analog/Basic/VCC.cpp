#include "components/ElectricalMagnetic/Analog/Basic/VCC.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

VCC::VCC() { transConductance = parameter("transConductance", "S", 1.0, "Transconductance"); }

void VCC::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(i2 == v1 * transConductance);
  eq.add(i1 == 0.0);
}

CAUSEWAY_COMPONENT(VCC, "ElectricalMagnetic.Analog.Basic.VCC",
                   "Linear voltage-controlled current source: i2 = v1*transConductance, i1 = 0");

}  // namespace causeway::components::electrical
