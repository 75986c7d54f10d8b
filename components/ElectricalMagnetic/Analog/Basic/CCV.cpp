#include "components/ElectricalMagnetic/Analog/Basic/CCV.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CCV::CCV() { transResistance = parameter("transResistance", "Ohm", 1.0, "Transresistance"); }

void CCV::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(v2 == i1 * transResistance);
  eq.add(v1 == 0.0);
}

CAUSEWAY_COMPONENT(CCV, "ElectricalMagnetic.Analog.Basic.CCV",
                   "Linear current-controlled voltage source: v2 = i1*transResistance, v1 = 0");

}  // namespace causeway::components::electrical
