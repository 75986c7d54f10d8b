// Hybrid models end to end: state events located by root finding, reinit,
// time events hit exactly, and the rows around events.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

constexpr double kG = 9.81, kRestitution = 0.8, kDrop = 1.0;

// Impact k (0-based) of a ball dropped from kDrop: t1 = sqrt(2 h0/g), then
// each flight lasts 2 e^k t1.
double impact_time(int k) {
  double t1 = std::sqrt(2 * kDrop / kG), t = t1;
  for (int j = 1; j <= k; ++j) t += 2 * std::pow(kRestitution, j) * t1;
  return t;
}

TEST(BouncingBall, ImpactTimesAndApexHeightsFollowTheAnalyticSequence) {
  auto run = simulate("examples/hybrid/bouncing_ball.yaml", {"--event-rows"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const CsvTable& table = run.table;
  // Event rows: the same time twice, v before (falling) and after (rising).
  std::vector<double> impacts, speeds_before, speeds_after;
  for (std::size_t r = 1; r < table.row_count(); ++r)
    if (table.time(r) == table.time(r - 1) && table.value(r - 1, "v") < 0 && table.value(r, "v") > 0) {
      impacts.push_back(table.time(r));
      speeds_before.push_back(table.value(r - 1, "v"));
      speeds_after.push_back(table.value(r, "v"));
    }
  ASSERT_GE(impacts.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(impacts[k], impact_time(k), 1e-6) << "impact " << k;
    EXPECT_NEAR(speeds_after[k], -kRestitution * speeds_before[k], 1e-9) << "impact " << k;
  }
  // Apex k between impacts k and k+1 at e^(2(k+1)) h0.
  for (int k = 0; k < 3; ++k) {
    double apex = 0;
    for (std::size_t r = 0; r < table.row_count(); ++r)
      if (table.time(r) > impacts[k] && table.time(r) < impacts[k + 1]) apex = std::max(apex, table.value(r, "h"));
    EXPECT_NEAR(apex, std::pow(kRestitution, 2 * (k + 1)) * kDrop, 1e-5) << "apex " << k;
  }
  // The ball never goes through the floor.
  for (std::size_t r = 0; r < table.row_count(); ++r) EXPECT_GT(table.value(r, "h"), -1e-9);
}

TEST(StepSource, TheStepIsATimeEventHitExactly) {
  // The RC step's source switches at startTime = 1 ms: with --event-rows the
  // result has two rows at exactly 0.001, the current jumping from 0 to V/R.
  auto run = simulate("examples/electrical/rc_step.yaml", {"--event-rows"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  int rows_at_step = 0;
  for (std::size_t r = 0; r < run.table.row_count(); ++r)
    if (run.table.time(r) == 1e-3) ++rows_at_step;
  EXPECT_EQ(rows_at_step, 3);  // left limit, right limit, and the grid row
  EXPECT_NEAR(run.table.value_at(1e-3 + 1e-5, "C.v"), 10 * (1 - std::exp(-1e-2)), 1e-6);
}

}  // namespace
}  // namespace causeway::e2e

namespace causeway::e2e {
namespace {

TEST(SampledPI, SettlesLikeTheContinuousLoopWithOneUpdatePerSample) {
  auto run = simulate("examples/discrete/sampled_pi.yaml", {"--stats"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_NE(run.cli.err.find("events = 999"), std::string::npos) << run.cli.err;
  // The loop is w = 1 - exp(-t/0.05) up to the sample-and-hold delay.
  for (double t : {0.05, 0.1, 0.2}) {
    double expected = 1 - std::exp(-t / 0.05);
    EXPECT_NEAR(run.table.value_at(t, "w"), expected, 0.02) << "t = " << t;
  }
  EXPECT_NEAR(run.table.value_at(1.0, "w"), 1.0, 1e-5);  // integral action: no error left
  // u is held between samples: constant inside each 1 ms period.
  EXPECT_NEAR(run.table.value_at(0.5, "e"), 1.0 - run.table.value_at(0.5, "w"), 1e-3);
}

}  // namespace
}  // namespace causeway::e2e
