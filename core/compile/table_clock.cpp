#include "core/compile/table_clock.hpp"

#include <cmath>
#include <limits>

#include "core/symbolic/analysis.hpp"
#include "core/symbolic/differentiate.hpp"
#include "core/symbolic/interpolation.hpp"

namespace causeway::compile {

using symbolic::Expr;

TableClock::TableClock(const std::vector<events::TableSegment>& segments,
                       const std::function<double(const Expr&)>& parameter_value) {
  for (const auto& s : segments) {
    Clock c;
    c.table = s.table;
    c.discontinuities_only = s.discontinuities_only;
    Expr slope = symbolic::differentiate_time(s.argument, [](symbolic::SymbolId) { return Expr(0.0); });
    if (!symbolic::contains_op(slope, symbolic::Op::Time)) {
      c.b = parameter_value(slope);
      // a = u(0): time enters only through the affine part.
      c.a = parameter_value(symbolic::rewrite(s.argument, [](const Expr& n) -> std::optional<Expr> {
        if (n.op() == symbolic::Op::Time) return Expr(0.0);
        return std::nullopt;
      }));
      c.affine = c.b > 0 && std::isfinite(c.a) && std::isfinite(c.b);
    }
    clocks_.push_back(c);
  }
}

double TableClock::tolerance(const Clock& c, double t) const {
  // What rounding leaves of u at an instant computed as (x - a)/b.
  return c.b * 1e-11 * std::max(1.0, std::abs(t)) + 1e-14 * std::max(1.0, std::abs(c.a + c.b * t));
}

void TableClock::set(double t, double* segments) const {
  for (std::size_t k = 0; k < clocks_.size(); ++k) {
    const Clock& c = clocks_[k];
    const auto& table = symbolic::table_1d(c.table);
    if (!c.affine) {
      segments[k] = symbolic::Table1D::kSearch;
      continue;
    }
    double u = c.a + c.b * t;
    double next = table.next_breakpoint(u, false);
    if (next - u <= tolerance(c, t)) u = next;  // at the breakpoint, up to rounding
    segments[k] = table.segment(u);
  }
}

double TableClock::next_time(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const Clock& c : clocks_) {
    if (!c.affine) continue;
    const auto& table = symbolic::table_1d(c.table);
    double u = c.a + c.b * t + tolerance(c, t);
    double x = table.next_breakpoint(u, c.discontinuities_only);
    if (std::isfinite(x)) next = std::min(next, (x - c.a) / c.b);
  }
  return next;
}

}  // namespace causeway::compile
