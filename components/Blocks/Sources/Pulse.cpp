#include "components/Blocks/Sources/Pulse.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

Pulse::Pulse() {
  amplitude = parameter("amplitude", "", 1.0, "Amplitude of pulse");
  width = parameter("width", "", 50.0, "Width of pulse in % of period");
  period = parameter("period", "s", 1.0, "Time for one period");
  nperiod = integer_parameter("nperiod", -1,
                              "Number of periods (< 0 means infinite number of periods)");
  offset = parameter("offset", "", 0.0, "Offset of output signals");
  startTime = parameter("startTime", "s", 0.0, "Output = offset for time < startTime");
  T_start = discrete_variable("T_start", "s", {.description = "Start time of current period"});
  find_variable("T_start")->start = startTime;
}

void Pulse::equations(model::Equations& eq) const {
  Expr t = Expr::time();
  Expr sampled = Expr::create(Op::Sample, {startTime, period});
  eq.add(T_start == if_then_else(sampled, t, pre(T_start)));
  // Period number k = (T_start - startTime)/period; the pulses end once k >= nperiod
  // (nperiod >= 0). Both sides change only at events: no zero crossing needed.
  Expr over = no_event(Expr::create(
      Op::And, {greater_equal(nperiod, 0.0),
                greater_equal(T_start, startTime + (nperiod - 0.5) * period)}));
  Expr off = Expr::create(Op::Or, {less(t, startTime), over});
  Expr pulse = if_then_else(less(t, T_start + period * width / 100.0), amplitude, 0.0);
  eq.add(y == offset + if_then_else(off, 0.0, pulse));
}

CAUSEWAY_COMPONENT(Pulse, "Blocks.Sources.Pulse",
                   "Generate pulse signal of type Real: amplitude for width % of each period "
                   "from startTime on, nperiod times (< 0: forever)");

}  // namespace causeway::components::blocks
