// Blocks.Sources.Trapezoid: the four shapes of netlists/trapezoids.yaml against
// the trapezoid computed by hand at every output row, its edges as time events
// at their exact instants, and nperiod.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/components/blocks/simulation.hpp"

namespace causeway::components::testing {
namespace {

struct Shape {
  std::string name;
  double amplitude, rising, width, falling, period;
  int nperiod;
  double offset, startTime;
};

const Shape kShaped{"shaped", 2, 0.1, 0.2, 0.3, 1, 2, 0.5, 0.25};
const Shape kSquare{"square", 1, 0, 0.5, 0, 1, -1, 0, 0};  // MSL's defaults
const Shape kTriangle{"triangle", 1, 0.5, 0, 0.5, 1, -1, 0, 0};
const Shape kCut{"cut", 1, 0.2, 0.5, 0.6, 1, -1, 0, 0};

// The trapezoid by hand, from the period number k = floor((t - startTime)/period).
double by_hand(const Shape& s, double t) {
  if (t < s.startTime) return s.offset;
  const double k = std::floor((t - s.startTime) / s.period);
  if (s.nperiod >= 0 && k >= s.nperiod) return s.offset;
  const double tau = t - s.startTime - k * s.period;
  const double end_width = s.rising + s.width, end_falling = end_width + s.falling;
  if (tau < s.rising) return s.offset + s.amplitude * tau / s.rising;
  if (tau < end_width) return s.offset + s.amplitude;
  if (tau < end_falling) return s.offset + s.amplitude * (end_falling - tau) / s.falling;
  return s.offset;
}

// The rows at exactly `t` (an event gives two: before and after).
std::vector<std::size_t> rows_at(const e2e::CsvTable& table, double t) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < table.row_count(); ++r)
    if (std::abs(table.time(r) - t) <= 1e-13) rows.push_back(r);
  return rows;
}

bool is_event_time(const e2e::CsvTable& table, std::size_t r) {
  return (r > 0 && table.time(r - 1) == table.time(r)) ||
         (r + 1 < table.row_count() && table.time(r + 1) == table.time(r));
}

class TrapezoidRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new SimulationRun(
        run_netlist("tests/components/blocks/netlists/trapezoids.yaml", /*event_rows=*/true));
  }
  static void TearDownTestSuite() { delete run_; }
  static const e2e::CsvTable& table() { return run_->table; }
  static SimulationRun* run_;
};
SimulationRun* TrapezoidRun::run_ = nullptr;

TEST_F(TrapezoidRun, FollowsTheHandTrapezoidAtEveryGridRow) {
  ASSERT_GT(table().row_count(), 350u);
  for (const Shape* s : {&kShaped, &kSquare, &kTriangle, &kCut}) {
    double worst = 0.0;
    for (std::size_t r = 0; r < table().row_count(); ++r) {
      if (is_event_time(table(), r)) continue;  // grid rows are 5 ms from every edge
      const double t = table().time(r);
      worst = std::max(worst, std::abs(table().value(r, s->name + ".y") - by_hand(*s, t)));
    }
    EXPECT_LT(worst, 1e-12) << s->name;
  }
}

TEST_F(TrapezoidRun, RisesAndFallsWithTheGivenSlopes) {
  // shaped: rising slope amplitude/rising = 20 /s from 0.25 s, falling slope
  // -amplitude/falling = -6.667 /s from 0.55 s; the same one period later.
  for (double period_start : {0.25, 1.25}) {
    const double t_rise = period_start + 0.035, t_fall = period_start + 0.455;
    EXPECT_NEAR(table().value_at(t_rise, "shaped.y"), 0.5 + 20 * 0.035, 1e-12);  // 1.2
    EXPECT_NEAR(table().value_at(period_start + 0.205, "shaped.y"), 2.5, 1e-12);
    EXPECT_NEAR(table().value_at(t_fall, "shaped.y"), 0.5 + 2 * (0.6 - 0.455) / 0.3, 1e-12);
    EXPECT_NEAR(table().value_at(period_start + 0.705, "shaped.y"), 0.5, 1e-12);
    const double slope_up =
        (table().value_at(t_rise + 0.05, "shaped.y") - table().value_at(t_rise, "shaped.y")) / 0.05;
    const double slope_down =
        (table().value_at(t_fall + 0.1, "shaped.y") - table().value_at(t_fall, "shaped.y")) / 0.1;
    EXPECT_NEAR(slope_up, 20.0, 1e-9);
    EXPECT_NEAR(slope_down, -2.0 / 0.3, 1e-9);
  }
  // triangle: up 2 /s, down 2 /s; cut: its falling edge is cut off at 0.5 by the next period.
  EXPECT_NEAR(table().value_at(0.125, "triangle.y"), 0.25, 1e-12);
  EXPECT_NEAR(table().value_at(1.755, "triangle.y"), 0.49, 1e-12);
  EXPECT_NEAR(table().value_at(2.995, "cut.y"), (1.3 - 0.995) / 0.6, 1e-12);
}

TEST_F(TrapezoidRun, StopsAfterNperiodPeriods) {
  // shaped: nperiod = 2, so from 2.25 s on the output is the offset, where a
  // third period would have risen to 2.5.
  for (double t : {2.285, 2.455, 2.705, 3.285})
    EXPECT_DOUBLE_EQ(table().value_at(t, "shaped.y"), 0.5) << t;
  EXPECT_DOUBLE_EQ(table().value_at(0.245, "shaped.count"), -1.0);  // MSL's count
  EXPECT_DOUBLE_EQ(table().value_at(0.255, "shaped.count"), 0.0);
  EXPECT_DOUBLE_EQ(table().value_at(1.255, "shaped.count"), 1.0);
  EXPECT_DOUBLE_EQ(table().value_at(2.255, "shaped.count"), 2.0);
}

TEST_F(TrapezoidRun, EdgesAreTimeEventsAtTheirExactInstants) {
  EXPECT_EQ(run_->result.zero_crossing_functions, 0);  // nothing is root-found
  // The square wave jumps at each edge: before/after rows at exactly k/2 s.
  for (int k = 1; k <= 6; ++k) {
    const double edge = 0.5 * k;
    const std::vector<std::size_t> rows = rows_at(table(), edge);
    ASSERT_GE(rows.size(), 2u) << "no event rows at " << edge;
    const bool rising = k % 2 == 0;
    EXPECT_EQ(table().value(rows.front(), "square.y"), rising ? 0.0 : 1.0) << edge;
    EXPECT_EQ(table().value(rows.back(), "square.y"), rising ? 1.0 : 0.0) << edge;
  }
  // shaped: the corners at 0.25, 0.35, 0.55, 0.85 s (+1 s) are events too.
  for (double edge : {0.25, 0.35, 0.55, 0.85, 1.25, 1.35, 1.55, 1.85})
    EXPECT_GE(rows_at(table(), edge).size(), 2u) << "no event rows at " << edge;
  // cut: from 0.5 (falling, cut off) to 0 at the start of each period.
  const std::vector<std::size_t> at_one = rows_at(table(), 1.0);
  ASSERT_GE(at_one.size(), 2u);
  EXPECT_NEAR(table().value(at_one.front(), "cut.y"), 0.5, 1e-12);
  EXPECT_EQ(table().value(at_one.back(), "cut.y"), 0.0);
}

}  // namespace
}  // namespace causeway::components::testing
