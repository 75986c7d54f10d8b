#include "components/Blocks/Sources/waveforms.hpp"

#include <string>
#include <vector>

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

namespace {

Expr declare_count(model::Component& source, const std::string& name,
                   const std::string& description) {
  model::Variable& count = source.add_variable(name, "", {.description = description});
  count.variability = model::Variability::Discrete;
  count.kind = model::ValueKind::Integer;
  count.start = Expr(-1.0);
  return count.expr();
}

// when clock then counter = pre(counter) + 1 (and the extra equations) end when
void count_instants(model::Equations& eq, const Expr& clock, const Expr& counter,
                    const std::vector<model::Equation>& extra = {}) {
  model::WhenClause when;
  when.condition = clock;
  when.equations.push_back(counter == pre(counter) + 1.0);
  when.equations.insert(when.equations.end(), extra.begin(), extra.end());
  eq.add_when(std::move(when));
}

}  // namespace

TrapezoidWaveform declare_trapezoid(model::Component& source,
                                    const TrapezoidParameters& parameters) {
  TrapezoidWaveform w;
  w.parameters = parameters;
  model::Variable& T_start =
      source.add_variable("T_start", "s", {.description = "Start time of current period"});
  T_start.variability = model::Variability::Discrete;
  T_start.start = parameters.startTime;
  w.T_start = T_start.expr();
  w.count = declare_count(source, "count", "Period count");
  w.count_high =
      declare_count(source, "count_high", "Period count when the width phase last began");
  w.count_falling =
      declare_count(source, "count_falling", "Period count when the falling phase last began");
  w.count_low =
      declare_count(source, "count_low", "Period count when the falling phase last ended");
  return w;
}

Expr trapezoid_equations(model::Equations& eq, const TrapezoidWaveform& w) {
  const TrapezoidParameters& p = w.parameters;
  const Expr t = Expr::time();
  const Expr T_rising = p.rising, T_width = T_rising + p.width, T_falling = T_width + p.falling;
  auto clock = [&](const Expr& start) { return Expr::create(Op::Sample, {start, p.period}); };
  count_instants(eq, clock(p.startTime), w.count, {w.T_start == t});
  count_instants(eq, clock(p.startTime + T_rising), w.count_high);
  count_instants(eq, clock(p.startTime + T_width), w.count_falling);
  count_instants(eq, clock(p.startTime + T_falling), w.count_low);

  auto logical_or = [](const Expr& a, const Expr& b) { return Expr::create(Op::Or, {a, b}); };
  const Expr over = logical_or(
      Expr::create(Op::Eq, {p.nperiod, Expr(0.0)}),
      Expr::create(Op::And, {greater(p.nperiod, 0.0), greater_equal(w.count, p.nperiod)}));
  const Expr off = logical_or(less(t, p.startTime), over);
  // In this period: a phase has begun when its clock's count caught up with count.
  auto begun = [&](const Expr& phase_count) { return greater_equal(phase_count, w.count); };
  const Expr shape = if_then_else(
      begun(w.count_low), 0.0,
      if_then_else(begun(w.count_falling), p.amplitude * (w.T_start + T_falling - t) / p.falling,
                   if_then_else(begun(w.count_high), p.amplitude,
                                p.amplitude * (t - w.T_start) / p.rising)));
  return p.offset + if_then_else(off, 0.0, shape);
}

}  // namespace causeway::components::blocks
