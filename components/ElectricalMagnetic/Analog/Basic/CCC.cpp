#include "components/ElectricalMagnetic/Analog/Basic/CCC.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CCC::CCC() { gain = parameter("gain", "1", 1.0, "Current gain"); }

void CCC::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(i2 == i1 * gain);
  eq.add(v1 == 0.0);
}

CAUSEWAY_COMPONENT(CCC, "ElectricalMagnetic.Analog.Basic.CCC",
                   "Linear current-controlled current source: i2 = i1*gain, v1 = 0");

}  // namespace causeway::components::electrical
