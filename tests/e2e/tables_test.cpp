// End-to-end: table blocks and array values (examples/blocks/speed_profile_table.yaml,
// traction_curve.yaml, examples/reference/arrays_and_tables.yaml) against
// their stated solutions: areas under a tabulated profile, the analytic
// motion under a tabulated force, hand interpolation, and the left and right
// limits at a table's jump.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

TEST(SpeedProfileTable, DistanceIsTheAreaUnderTheCsvProfile) {
  auto run = simulate("examples/blocks/speed_profile_table.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  ASSERT_EQ(t.row_count(), 67u);  // 0 .. 660 s every 10 s
  // Accelerating at 97.2/180 m/s^2, cruising, braking: piecewise exact areas.
  const double a = 97.2 / 180;
  EXPECT_NEAR(t.value_at(100, "distance.y"), 0.5 * a * 100 * 100, 1e-4);
  EXPECT_NEAR(t.value_at(180, "distance.y"), 8748, 1e-4);
  EXPECT_NEAR(t.value_at(480, "distance.y"), 8748 + 29160, 1e-4);
  EXPECT_NEAR(t.value_at(660, "distance.y"), 46656, 1e-4);
  EXPECT_NEAR(t.value_at(600, "profile.y[1]"), 97.2 * 60 / 180, 1e-9);
  EXPECT_DOUBLE_EQ(t.value_at(470, "profile.y[2]"), 1.0);
  EXPECT_DOUBLE_EQ(t.value_at(490, "profile.y[2]"), 0.0);
}

TEST(SpeedProfileTable, TheJumpHasItsLeftAndRightLimitsAtTheExactInstant) {
  auto run = simulate("examples/blocks/speed_profile_table.yaml", {"--event-rows"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  std::vector<double> notch_at_480;
  for (size_t k = 0; k < t.row_count(); ++k)
    if (t.time(k) == 480.0) notch_at_480.push_back(t.value(k, "profile.y[2]"));
  // Left limit, right limit, then the grid row (after the event).
  ASSERT_EQ(notch_at_480.size(), 3u);
  EXPECT_EQ(notch_at_480[0], 1.0);
  EXPECT_EQ(notch_at_480[1], 0.0);
  EXPECT_EQ(notch_at_480[2], 0.0);
  // The breakpoints inside the run (180 and 480 s) are events at their exact times.
  for (double breakpoint : {180.0, 480.0}) {
    int rows = 0;
    for (size_t k = 0; k < t.row_count(); ++k) rows += t.time(k) == breakpoint;
    EXPECT_EQ(rows, 3) << "at " << breakpoint << " s";
  }
}

TEST(SpeedProfileTable, AnotherRouteFileBySetOfTheStringParameter) {
  auto run = simulate("examples/blocks/speed_profile_table.yaml",
                      {"--set", "route=" + source_path("examples/blocks/data/speed_profile_short.csv")});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  // 60 s to 50 m/s, 60 s at 50 m/s, 60 s braking: 1500 + 3000 + 1500 m, then at rest.
  EXPECT_NEAR(t.value_at(60, "distance.y"), 1500, 1e-4);
  EXPECT_NEAR(t.value_at(180, "distance.y"), 6000, 1e-4);
  EXPECT_NEAR(t.value_at(660, "distance.y"), 6000, 1e-4);
  EXPECT_DOUBLE_EQ(t.value_at(300, "profile.y[1]"), 0.0);
}

TEST(TractionCurve, ConstantEffortPhaseIsUniformAcceleration) {
  auto run = simulate("examples/blocks/traction_curve.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  // F = 300 kN on 500 t: a = 0.6 m/s^2 while v < 20 m/s (t < 33.3 s).
  for (double time : {5.0, 20.0, 33.0}) {
    EXPECT_NEAR(t.value_at(time, "train.v"), 0.6 * time, 1e-6) << time;
    EXPECT_NEAR(t.value_at(time, "train.s"), 0.3 * time * time, 1e-5) << time;
  }
  // Beyond 20 m/s the effort follows the table at the current speed.
  double v = t.value_at(60, "train.v");
  ASSERT_GT(v, 20.0);
  ASSERT_LT(v, 40.0);
  EXPECT_NEAR(t.value_at(60, "effort.y[1]"), 300e3 - 150e3 * (v - 20) / 20, 1e-3);
  // The speed still rises, ever slower: dv/dt = F(v)/m.
  EXPECT_GT(t.value_at(120, "train.v"), v);
}

TEST(ArraysAndTables, VectorsMatricesAndLiteralsGiveTheHandValues) {
  auto run = simulate("examples/reference/arrays_and_tables.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  ASSERT_EQ(t.row_count(), 7u);
  const double stairs[] = {10, 10, 20, 20, 30, 30, 30};
  for (size_t k = 0; k < t.row_count(); ++k) {
    double u = t.time(k);  // the ramp rises 1 per second
    EXPECT_DOUBLE_EQ(t.value(k, "stairs.y[1]"), stairs[k]) << u;
    EXPECT_NEAR(t.value(k, "map.y"), 10 * u + 5, 1e-12) << u;
    EXPECT_NEAR(t.value(k, "z"), 2 * stairs[k] - (10 * u + 5), 1e-12) << u;
  }
}

}  // namespace
}  // namespace causeway::e2e
