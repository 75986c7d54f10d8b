#pragma once
// The time events of tables over time (CombiTimeTable, TimeTable): each
// table's argument is affine in time, u = a + b*time, so the instants at
// which it reaches the next abscissa are known ahead and hit exactly; at each
// one the held segment (events::TableSegment) moves on.
#include <functional>
#include <vector>

#include "core/events/hybrid_system.hpp"

namespace causeway::compile {

class TableClock {
 public:
  TableClock() = default;
  // `parameter_value` evaluates an expression over parameters.
  TableClock(const std::vector<events::TableSegment>& segments,
             const std::function<double(const symbolic::Expr&)>& parameter_value);

  // The segments at t (right limits: a breakpoint reached belongs to the
  // segment it starts), written to segments[k].
  void set(double t, double* segments) const;
  // The first breakpoint instant after t, +inf when none.
  double next_time(double t) const;

 private:
  struct Clock {
    int table = 0;
    bool affine = false;  // u = a + b*time with b > 0; otherwise the segment is searched
    double a = 0.0, b = 0.0;
    bool discontinuities_only = false;
  };
  double tolerance(const Clock& c, double t) const;
  std::vector<Clock> clocks_;
};

}  // namespace causeway::compile
