// Blocks.Discrete and the pulse sources end to end: sampled values held
// exactly between the sample instants k*T, edges exactly at their instants.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/solve/uniform_times.hpp"
#include "tests/components/logical/event_simulation.hpp"

namespace causeway::components::testing {
namespace {

// Time events are hit exactly (up to the rounding of k*T).
constexpr double kInstantTolerance = 1e-12;
// Edges of relations on time and a discrete variable, when located by root finding.
constexpr double kRootTolerance = 1e-7;

void expect_times(const std::vector<double>& actual, const std::vector<double>& expected,
                  double tolerance, const char* name) {
  ASSERT_EQ(actual.size(), expected.size()) << name;
  for (size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(actual[k], expected[k], tolerance) << name << " switching " << k;
}

std::vector<double> instants(double first, double period, double before) {
  std::vector<double> times;
  for (int k = 0; first + k * period < before - 1e-9; ++k) times.push_back(first + k * period);
  return times;
}

// The index k of the sample interval [first + k*T, first + (k+1)*T) of row r
// for column `name`: of the rows written at an instant (output grid point,
// before and after the event, in any order), those followed by a different
// value there are before the event and belong to the previous interval.
// Sample instants are the decimal first + k*period (solve::UniformTimes: 0.3,
// not 0.1*3 = 0.30000000000000004), the same double as a grid row there.
int interval_of(const e2e::CsvTable& table, size_t r, const std::string& name, double first,
                double period) {
  double t = table.time(r);
  int k = static_cast<int>(std::floor((t - first) / period + 1e-9));
  double instant = solve::UniformTimes(first, period).at(k);  // as the engine computes it
  if (t < instant) return k - 1;        // a grid row a rounding error before the instant
  if (t > instant) return k;
  for (size_t later = r + 1; later < table.row_count() && table.time(later) == t; ++later)
    if (table.value(later, name) != table.value(r, name)) return k - 1;
  return k;
}

class SampledRamp : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = simulate_with_event_rows("tests/components/logical/netlists/sampled.yaml");
  }
  static EventRun run_;
  const e2e::CsvTable& table() const { return run_.table; }
};
EventRun SampledRamp::run_;

TEST_F(SampledRamp, SamplerAndHoldKeepTheValueOfTheLastInstant) {
  expect_times(switching_times(table(), "sampler.y"), instants(0.1, 0.1, 1.0), kInstantTolerance,
               "sampler.y");
  expect_times(switching_times(table(), "hold.y"), instants(0.1, 0.1, 1.0), kInstantTolerance,
               "hold.y");
  // The instant at stopTime = 1 is not an event of the run: rows up to it.
  for (size_t r = 0; table().time(r) < 1.0 - 1e-9; ++r) {
    ASSERT_NEAR(table().value(r, "sampler.y"), 0.1 * interval_of(table(), r, "sampler.y", 0.0, 0.1),
                1e-12) << "t = " << table().time(r);
    ASSERT_NEAR(table().value(r, "hold.y"), 0.1 * interval_of(table(), r, "hold.y", 0.0, 0.1), 1e-12) << "t = " << table().time(r);
  }
}

TEST_F(SampledRamp, UnitDelayOutputsThePreviousSample) {
  for (size_t r = 0; table().time(r) < 1.0 - 1e-9; ++r) {
    int k = interval_of(table(), r, "delay.y", 0.0, 0.1);
    double expected = k == 0 ? -1.0 : 0.1 * (k - 1);  // y_start before the first instant
    ASSERT_NEAR(table().value(r, "delay.y"), expected, 1e-12) << "t = " << table().time(r);
  }
}

class Pulses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = simulate_with_event_rows("tests/components/logical/netlists/pulses.yaml");
  }
  static EventRun run_;
  const e2e::CsvTable& table() const { return run_.table; }
};
EventRun Pulses::run_;

TEST_F(Pulses, PulseRisesEveryPeriodForNperiodPeriods) {
  expect_times(switching_times(table(), "pulse.y"), {0.1, 0.16, 0.3, 0.36, 0.5, 0.56},
               kRootTolerance, "pulse.y");
  EXPECT_EQ(table().value_at(0.05, "pulse.y"), 1.0);   // offset before startTime
  EXPECT_EQ(table().value_at(0.12, "pulse.y"), 3.0);   // offset + amplitude
  EXPECT_EQ(table().value_at(0.2, "pulse.y"), 1.0);
  EXPECT_EQ(table().value_at(0.75, "pulse.y"), 1.0);   // nperiod = 3 periods are over
}

TEST_F(Pulses, BooleanPulseIsTrueForWidthPercentOfEachPeriod) {
  expect_times(switching_times(table(), "boolPulse.y"), {0.2, 0.3, 0.6, 0.7, 1.0, 1.1},
               kRootTolerance, "boolPulse.y");
  EXPECT_EQ(table().value_at(0.1, "boolPulse.y"), 0.0);
  EXPECT_EQ(table().value_at(0.25, "boolPulse.y"), 1.0);
}

TEST_F(Pulses, BooleanStepAndConstant) {
  expect_times(switching_times(table(), "boolStep.y"), {0.3525}, kInstantTolerance, "boolStep.y");
  EXPECT_EQ(table().value(0, "boolStep.y"), 1.0);  // startValue = true
  EXPECT_TRUE(switching_times(table(), "off.y").empty());
  EXPECT_EQ(table().value(0, "off.y"), 0.0);
}

}  // namespace
}  // namespace causeway::components::testing
