#include "components/Blocks/Sources/BooleanPulse.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

BooleanPulse::BooleanPulse() {
  width = parameter("width", "", 50.0, "Width of pulse in % of period");
  period = parameter("period", "s", 1.0, "Time for one period");
  startTime = parameter("startTime", "s", 0.0, "Time instant of first pulse");
  pulseStart = discrete_variable("pulseStart", "s", {.description = "Start time of pulse"});
  find_variable("pulseStart")->start = startTime;
}

void BooleanPulse::equations(model::Equations& eq) const {
  Expr sampled = Expr::create(Op::Sample, {startTime, period});
  eq.add(pulseStart == if_then_else(sampled, Expr::time(), pre(pulseStart)));
  Expr t = Expr::time();
  eq.add(y == Expr::create(Op::And, {greater_equal(t, pulseStart),
                                     less(t, pulseStart + period * width / 100.0)}));
}

CAUSEWAY_COMPONENT(BooleanPulse, "Blocks.Sources.BooleanPulse",
                   "Generate pulse signal of type Boolean: true for width % of each period "
                   "from startTime on");

}  // namespace causeway::components::blocks
