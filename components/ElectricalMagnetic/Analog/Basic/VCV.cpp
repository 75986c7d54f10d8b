#include "components/ElectricalMagnetic/Analog/Basic/VCV.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

VCV::VCV() { gain = parameter("gain", "1", 1.0, "Voltage gain"); }

void VCV::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  eq.add(v2 == v1 * gain);
  eq.add(i1 == 0.0);
}

CAUSEWAY_COMPONENT(VCV, "ElectricalMagnetic.Analog.Basic.VCV",
                   "Linear voltage-controlled voltage source: v2 = v1*gain, i1 = 0");

}  // namespace causeway::components::electrical
