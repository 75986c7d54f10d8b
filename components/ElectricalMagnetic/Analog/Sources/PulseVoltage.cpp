#include "components/ElectricalMagnetic/Analog/Sources/PulseVoltage.hpp"

#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

PulseVoltage::PulseVoltage() {
  V = parameter("V", "V", 1.0, "Amplitude of pulse");
  width = parameter("width", "1", 50.0, "Width of pulse in % of period");
  period = parameter("period", "s", 1.0, "Time for one period");
  nperiod = integer_parameter("nperiod", -1, "Number of periods (< 0 means infinite number of periods)");
  offset = parameter("offset", "V", 0.0, "Voltage offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
  count = integer_variable("count", {.start = 0.0, .description = "Number of periods begun"});
  high = boolean_variable("high", {.start = 0.0, .description = "True during the pulse"});
}

void PulseVoltage::equations(model::Equations& eq) const {
  using symbolic::Expr;
  using symbolic::Op;
  OnePort::equations(eq);
  const Expr rising = Expr::create(Op::Sample, {startTime, period});
  const Expr falling = Expr::create(Op::Sample, {startTime + width / 100.0 * period, period});
  model::WhenClause on_fall{falling, {high == 0.0, count == pre(count)}, {}, {}, {}, {}, {}};
  eq.add_when(model::WhenClause{
      rising, {high == 1.0, count == pre(count) + 1.0}, {}, {on_fall}, {}, {}, {}});
  const Expr within_nperiod = logical_or(less(nperiod, 0.0), less_equal(count, nperiod));
  eq.add(v == offset + if_then_else(logical_and(high, within_nperiod), V, 0.0));
}

CAUSEWAY_COMPONENT(PulseVoltage, "ElectricalMagnetic.Analog.Sources.PulseVoltage",
                   "Pulse voltage source: offset + V during width % of each period from startTime");

}  // namespace causeway::components::electrical
