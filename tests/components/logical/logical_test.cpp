// Blocks.Logical and Blocks.Math.BooleanToReal end to end on u = sin(2*pi*t):
// the switching instants are the roots of u = threshold, known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/components/logical/event_simulation.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kRootTolerance = 1e-7;  // state events located by root finding

void expect_times(const std::vector<double>& actual, const std::vector<double>& expected,
                  const char* name) {
  ASSERT_EQ(actual.size(), expected.size()) << name;
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(actual[k], expected[k], kRootTolerance) << name << " switching " << k;
}

class LogicOnASine : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { run_ = simulate_with_event_rows("tests/components/logical/netlists/logic.yaml"); }
  static EventRun run_;
  const e2e::CsvTable& table() const { return run_.table; }
};
EventRun LogicOnASine::run_;

// sin(2*pi*t) = 0.5 at t = 1/12, 5/12 (+1); = -0.5 at t = 7/12, 11/12.
const std::vector<double> kAboveHalf = {1.0 / 12, 5.0 / 12, 13.0 / 12, 17.0 / 12};

TEST_F(LogicOnASine, ThresholdsSwitchAtTheRootsOfTheSine) {
  expect_times(switching_times(table(), "gt.y"), kAboveHalf, "gt.y");
  expect_times(switching_times(table(), "lt.y"), {7.0 / 12, 11.0 / 12}, "lt.y");
  EXPECT_EQ(table().value(0, "gt.y"), 0.0);
  EXPECT_EQ(table().value(0, "lt.y"), 0.0);
}

TEST_F(LogicOnASine, ComparisonsOfTwoInputsSwitchLikeTheThreshold) {
  expect_times(switching_times(table(), "greater.y"), kAboveHalf, "greater.y");
  expect_times(switching_times(table(), "less.y"), kAboveHalf, "less.y");
  EXPECT_EQ(table().value(0, "less.y"), 1.0);  // sin(0) = 0 < 0.5
}

TEST_F(LogicOnASine, NotAndOrCombineTheirInputsAtEveryRow) {
  expect_times(switching_times(table(), "either.y"),
               {1.0 / 12, 5.0 / 12, 7.0 / 12, 11.0 / 12, 13.0 / 12, 17.0 / 12}, "either.y");
  for (size_t r = 0; r < table().row_count(); ++r) {
    double gt = table().value(r, "gt.y"), lt = table().value(r, "lt.y");
    ASSERT_EQ(table().value(r, "notGt.y"), 1.0 - gt) << "t = " << table().time(r);
    ASSERT_EQ(table().value(r, "either.y"), std::max(gt, lt)) << "t = " << table().time(r);
    ASSERT_EQ(table().value(r, "both.y"), 0.0) << "t = " << table().time(r);  // gt and not gt
  }
}

TEST_F(LogicOnASine, HysteresisSwitchesOnAtUHighAndOffAtULow) {
  // On when u rises through uHigh = 0.5, off only when it falls through uLow = -0.5.
  expect_times(switching_times(table(), "hyst.y"), {1.0 / 12, 7.0 / 12, 13.0 / 12}, "hyst.y");
  EXPECT_EQ(table().value(0, "hyst.y"), 0.0);  // pre_y_start = false, u(0) = 0 < uHigh
  for (size_t r = 0; r < table().row_count(); ++r) {
    double expected = table().value(r, "hyst.y") != 0.0 ? 3.0 : -1.0;  // realTrue, realFalse
    ASSERT_EQ(table().value(r, "toReal.y"), expected) << "t = " << table().time(r);
  }
}

TEST_F(LogicOnASine, SwitchPassesU1WhileU2IsTrueElseU3) {
  for (size_t r = 0; r < table().row_count(); ++r) {
    double expected = table().value(r, "gt.y") != 0.0 ? table().value(r, "sine.y") : 0.5;
    ASSERT_NEAR(table().value(r, "switch.y"), expected, 1e-12) << "t = " << table().time(r);
  }
}

// examples/discrete/hysteresis_thermostat.yaml: y(t) relaxes towards 20 (heater
// on) or 0 (off); the switchings are where it reaches the band edges 11 and 9.
TEST(OnOffThermostat, OscillatesBetweenTheBandEdgesWithTheAnalyticPeriod) {
  EventRun run = simulate_with_event_rows("examples/discrete/hysteresis_thermostat.yaml");
  std::vector<double> times = switching_times(run.table, "thermostat.y");
  ASSERT_GE(times.size(), 10u);
  const double tau = 100, half_period = tau * std::log(11.0 / 9.0);
  EXPECT_NEAR(times[0], tau * std::log(15.0 / 9.0), 1e-5);  // heating from 5 to 11
  for (size_t k = 1; k < times.size(); ++k) {
    EXPECT_NEAR(times[k] - times[k - 1], half_period, 1e-5) << "switching " << k;
    size_t row = run.table.row_at(times[k]);
    EXPECT_NEAR(run.table.value(row, "room.y"), k % 2 == 0 ? 11.0 : 9.0, 1e-6) << k;
  }
}

}  // namespace
}  // namespace causeway::components::testing
