// End-to-end: examples/electrical/rc_step.yaml and series_rlc.yaml against
// their closed-form solutions (stated in the netlists' header comments).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

constexpr double kStepTime = 1e-3;  // rc_step: V steps to 10 V at 1 ms
constexpr double kTau = 1e-3;       // R0*C0 = 1 kOhm * 1 uF

double rc_step_voltage(double t, double tau = kTau) {
  return t < kStepTime ? 0.0 : 10.0 * (1.0 - std::exp(-(t - kStepTime) / tau));
}

TEST(RcStepExample, ResultHasTheGridAndHeaderOfTheExperiment) {
  auto run = simulate("examples/electrical/rc_step.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "C.v", "R.i"}));
  ASSERT_EQ(table.row_count(), 1001u);  // 0 .. 10 ms every 10 us, both ends included
  for (size_t k = 0; k < table.row_count(); ++k)
    ASSERT_NEAR(table.time(k), k * 1e-5, 1e-15) << "row " << k;
  EXPECT_EQ(table.time(0), 0.0);
  EXPECT_EQ(table.time(1000), 0.01);  // the last row is exactly at stopTime
}

TEST(RcStepExample, CapacitorVoltageAndCurrentFollowTheExponential) {
  auto run = simulate("examples/electrical/rc_step.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  ASSERT_EQ(table.row_count(), 1001u);
  // Every row is checked, including those just after the step at 1 ms: the
  // step is not an event yet, but at tolerance 1e-6 the solver resolves the
  // transient to well within 1e-5 of the 10 V swing (measured ~1.2e-5 V).
  for (size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    double expected_current = t < kStepTime ? 0.0 : 10.0 / 1e3 * std::exp(-(t - kStepTime) / kTau);
    ASSERT_NEAR(table.value(k, "C.v"), rc_step_voltage(t), 1e-4) << "t = " << t;
    ASSERT_NEAR(table.value(k, "R.i"), expected_current, 1e-7) << "t = " << t;
  }
  // The values quoted in the netlist.
  EXPECT_NEAR(table.value_at(2e-3, "C.v"), 6.3212056, 1e-4);
  EXPECT_NEAR(table.value_at(10e-3, "C.v"), 9.9987659, 1e-4);
  EXPECT_NEAR(table.value_at(10e-3, "R.i"), 1.2341e-6, 1e-8);
}

// Series RLC: alpha = R/(2L), w0 = 1/sqrt(LC), wd = sqrt(w0^2 - alpha^2).
struct SeriesRlc {
  double alpha = 10.0 / (2 * 10e-3);
  double wd = std::sqrt(1.0 / (10e-3 * 10e-6) - alpha * alpha);
  double capacitor_voltage(double t) const {
    return 10.0 * (1.0 - std::exp(-alpha * t) * (std::cos(wd * t) + alpha / wd * std::sin(wd * t)));
  }
  double inductor_current(double t) const {
    return 10.0 / (wd * 10e-3) * std::exp(-alpha * t) * std::sin(wd * t);
  }
};

TEST(SeriesRlcExample, DampedOscillationMatchesTheClosedForm) {
  auto run = simulate("examples/electrical/series_rlc.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "C.v", "L.i"}));
  ASSERT_EQ(table.row_count(), 1001u);
  SeriesRlc rlc;
  // Global error of an rtol = 1e-6 run: 2e-5 of the 16 V peak, 4e-5 of the 0.25 A peak.
  for (size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    ASSERT_NEAR(table.value(k, "C.v"), rlc.capacitor_voltage(t), 3e-4) << "t = " << t;
    ASSERT_NEAR(table.value(k, "L.i"), rlc.inductor_current(t), 1e-5) << "t = " << t;
  }
  EXPECT_NEAR(table.value_at(2e-3, "C.v"), 6.3463775, 3e-4);
  EXPECT_NEAR(table.value_at(5e-3, "C.v"), 10.804583, 3e-4);
  EXPECT_NEAR(table.value_at(10e-3, "C.v"), 9.9358926, 3e-4);
  EXPECT_NEAR(table.value_at(1e-3, "L.i"), 3.7086267e-3, 1e-5);
  EXPECT_NEAR(table.value_at(2e-3, "L.i"), -4.4979716e-3, 1e-5);
}

TEST(SeriesRlcExample, FirstPeakOfTheCapacitorVoltage) {
  auto run = simulate("examples/electrical/series_rlc.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  ASSERT_GT(table.row_count(), 200u);
  const size_t cv = table.column("C.v");
  size_t peak = 1;  // the first local maximum
  while (peak + 1 < table.row_count() && !(table.row(peak)[cv] >= table.row(peak + 1)[cv])) ++peak;
  // A parabola through the three samples around the maximum locates the peak
  // between grid points.
  double y0 = table.row(peak - 1)[cv], y1 = table.row(peak)[cv], y2 = table.row(peak + 1)[cv];
  double h = table.time(peak) - table.time(peak - 1);
  double offset = (y0 - y2) / (2 * (y0 - 2 * y1 + y2));
  double peak_time = table.time(peak) + offset * h;
  double peak_value = y1 - (y0 - y2) * offset / 4;
  SeriesRlc rlc;
  const double expected_time = std::numbers::pi / rlc.wd;                           // 1.006115 ms
  const double expected_value = 10.0 * (1 + std::exp(-rlc.alpha * expected_time));  // 16.046791 V
  EXPECT_NEAR(peak_time, expected_time, 5e-8);
  EXPECT_NEAR(peak_value, expected_value, 2e-4);
  EXPECT_NEAR(expected_time, 1.006115e-3, 1e-9);  // the netlist's figures
  EXPECT_NEAR(expected_value, 16.046791, 1e-6);
}

}  // namespace
}  // namespace causeway::e2e
