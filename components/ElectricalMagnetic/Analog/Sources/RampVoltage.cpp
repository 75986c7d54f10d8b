#include "components/ElectricalMagnetic/Analog/Sources/RampVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

RampVoltage::RampVoltage() {
  V = parameter("V", "V", 1.0, "Height of ramp");
  duration = parameter("duration", "s", 2.0, "Duration of ramp");
  offset = parameter("offset", "V", 0.0, "Voltage offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void RampVoltage::equations(model::Equations& eq) const {
  using symbolic::Expr;
  OnePort::equations(eq);
  const Expr t = Expr::time();
  eq.add(v == offset + if_then_else(less(t, startTime), 0.0,
                                    if_then_else(less(t, startTime + duration),
                                                 (t - startTime) * V / duration, V)));
}

CAUSEWAY_COMPONENT(RampVoltage, "ElectricalMagnetic.Analog.Sources.RampVoltage",
                   "Ramp voltage source: offset, rising by V over duration from startTime");

}  // namespace causeway::components::electrical
