#include "core/compile/delay_lines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/compile/output_evaluator.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/differentiate.hpp"

namespace causeway::compile {

using symbolic::Expr;
using symbolic::SymbolId;

DelayLines::DelayLines(const analysis::DaeForm& form, const InputLayout& layout) {
  const auto& delays = form.hybrid.delays;
  if (delays.empty()) return;
  VariableExpressions expressions(form);
  symbolic::SymbolMap<double> parameters;
  for (const auto& p : form.parameters) parameters[p.symbol] = p.value;
  // Which slot symbols have a known derivative (differential slots).
  symbolic::SymbolMap<SymbolId> derivative_of;
  symbolic::SymbolMap<char> algebraic_or_derivative;
  for (const auto& s : form.slots) {
    if (s.differential) {
      derivative_of[s.symbol] = s.derivative;
      algebraic_or_derivative[s.derivative] = 1;
    } else {
      algebraic_or_derivative[s.symbol] = 1;
    }
  }
  std::vector<Expr> values, slopes;
  for (const auto& d : delays) {
    Line line;
    line.delay = symbolic::evaluate(d.time, [&](SymbolId s) { return *parameters.find(s); });
    if (!(line.delay > 0))
      throw ModelError("delay time of " + symbolic::symbol_name(d.symbol) + " must be positive (it is " +
                           std::to_string(line.delay) + ")",
                       d.where, d.origin);
    Expr e = expressions.in_slots(d.expression);
    line.has_slope = true;
    for (SymbolId s : symbolic::symbols_of(e)) line.has_slope = line.has_slope && !algebraic_or_derivative.contains(s);
    Expr slope = line.has_slope ? symbolic::differentiate_time(e, [&](SymbolId s) -> Expr {
                                    const SymbolId* d = derivative_of.find(s);
                                    return d ? Expr::symbol(*d) : Expr(0.0);
                                  })
                                : Expr(0.0);
    values.push_back(e);
    slopes.push_back(slope);
    lines_.push_back(std::move(line));
  }
  values.insert(values.end(), slopes.begin(), slopes.end());
  tape_ = layout.builder().build(values);
}

double DelayLines::shortest_delay() const {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& line : lines_) shortest = std::min(shortest, line.delay);
  return shortest;
}

void DelayLines::record(double t, const double* memory, bool after_event) {
  if (lines_.empty()) return;
  const auto& out = tape_.outputs();
  const std::size_t n = lines_.size();
  for (std::size_t k = 0; k < n; ++k) {
    Line& line = lines_[k];
    if (!line.history.empty()) {
      double last = line.history.back().t;
      if (t < last || (t == last && !after_event)) continue;
    }
    if (line.history.empty()) line.start = t;
    line.history.push_back({t, memory[out[k]], line.has_slope ? memory[out[n + k]] : 0.0});
    // What no delay can reach any more: older than t - T, keeping one point before.
    while (line.history.size() > 2 && line.history[1].t < t - line.delay) line.history.pop_front();
  }
}

void DelayLines::truncate_after(double t) {
  for (auto& line : lines_)
    while (line.history.size() > 1 && line.history.back().t > t) line.history.pop_back();
}

double DelayLines::value_of(const Line& line, double t) const {
  const auto& h = line.history;
  if (h.empty()) return std::nan("");
  double tau = t - line.delay;
  if (tau <= h.front().t) return h.front().value;  // before the start: e(t0)
  if (tau >= h.back().t) {
    // Beyond the history (a step longer than the delay): extend the last point.
    const Point& p = h.back();
    return p.value + p.slope * (tau - p.t);
  }
  // The last point at or before tau (the right limit at a jump).
  auto it = std::upper_bound(h.begin(), h.end(), tau, [](double x, const Point& p) { return x < p.t; });
  const Point& b = *it;
  const Point& a = *(it - 1);
  double dt = b.t - a.t;
  if (dt <= 0) return b.value;
  double s = (tau - a.t) / dt;
  if (!line.has_slope) return a.value + s * (b.value - a.value);
  double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
         h11 = s * s * (s - 1);
  return h00 * a.value + h10 * dt * a.slope + h01 * b.value + h11 * dt * b.slope;
}

double DelayLines::next_echo(double t, double margin) const {
  double next = std::numeric_limits<double>::infinity();
  for (const auto& line : lines_)
    for (int k = 1; k <= kEchoes; ++k) {
      double at = line.start + k * line.delay;
      if (at > t + margin) {
        next = std::min(next, at);
        break;
      }
    }
  return next;
}

void DelayLines::values_at(double t, double* out) const {
  for (std::size_t k = 0; k < lines_.size(); ++k) out[k] = value_of(lines_[k], t);
}

}  // namespace causeway::compile
