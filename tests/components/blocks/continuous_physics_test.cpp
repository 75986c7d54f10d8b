// Blocks.Continuous end to end: netlists simulated through the pipeline,
// compared with the analytic responses on every output row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/components/blocks/simulation.hpp"

namespace causeway::components::testing {
namespace {

using std::numbers::pi;

TEST(FirstOrderStepExample, FollowsTheExponentialOnEveryRow) {
  e2e::CsvTable table = simulate_netlist("examples/blocks/first_order_step.yaml");
  ASSERT_EQ(table.row_count(), 201u);  // 0 .. 2 s every 10 ms
  const double k = 2, T = 0.2, t0 = 0.5;
  for (size_t r = 0; r < table.row_count(); ++r) {
    double t = table.time(r);
    double expected = t < t0 ? 0.0 : k * (1 - std::exp(-(t - t0) / T));
    ASSERT_NEAR(table.value(r, "f.y"), expected, 1e-5) << "t = " << t;
  }
  EXPECT_NEAR(table.value_at(0.7, "f.y"), 1.2642411, 1e-5);
  EXPECT_NEAR(table.value_at(1.5, "f.y"), 1.9865241, 1e-5);
}

TEST(IntegratorOfASine, IsOneMinusCosineOverTwoPiF) {
  e2e::CsvTable table = simulate_netlist("tests/components/blocks/netlists/integrator_sine.yaml");
  ASSERT_EQ(table.row_count(), 401u);
  const double w = 2 * pi * 2.0;
  for (size_t r = 0; r < table.row_count(); ++r) {
    double t = table.time(r);
    ASSERT_NEAR(table.value(r, "integrator.y"), (1 - std::cos(w * t)) / w, 1e-7) << "t = " << t;
  }
}

TEST(SecondOrderExample, OvershootsAndPeaksAsTheAnalyticResponse) {
  e2e::CsvTable table = simulate_netlist("examples/blocks/second_order.yaml");
  ASSERT_EQ(table.row_count(), 3001u);  // 0 .. 3 s every 1 ms
  const double w = 10, D = 0.2, root = std::sqrt(1 - D * D), wd = w * root;
  size_t peak = 0;
  for (size_t r = 0; r < table.row_count(); ++r) {
    double t = table.time(r);
    double expected = 1 - std::exp(-D * w * t) * std::sin(wd * t + std::acos(D)) / root;
    ASSERT_NEAR(table.value(r, "s.y"), expected, 1e-5) << "t = " << t;
    if (table.value(r, "s.y") > table.value(peak, "s.y")) peak = r;
  }
  // The first maximum is the global one: overshoot exp(-pi*D/sqrt(1 - D^2)) at pi/wd.
  EXPECT_NEAR(table.value(peak, "s.y"), 1 + std::exp(-pi * D / root), 1e-4);
  EXPECT_NEAR(table.time(peak), pi / wd, 1e-3);
}

TEST(PILoopExample, SettlesOnTheSetpointWithTheClosedLoopTimeConstant) {
  e2e::CsvTable table = simulate_netlist("examples/blocks/pi_loop.yaml");
  ASSERT_EQ(table.row_count(), 301u);
  const double tau = 0.5 / (1.5 * 2.0), t0 = 0.2;
  for (size_t r = 0; r < table.row_count(); ++r) {
    double t = table.time(r);
    double expected = t < t0 ? 0.0 : 1 - std::exp(-(t - t0) / tau);
    ASSERT_NEAR(table.value(r, "plant.y"), expected, 1e-5) << "t = " << t;
  }
  const size_t last = table.row_count() - 1;
  EXPECT_NEAR(table.value(last, "error.y"), 0.0, 1e-6);  // no steady-state error
  EXPECT_NEAR(table.value(last, "plant.y"), 1.0, 1e-6);
  EXPECT_NEAR(table.value(last, "controller.x"), 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(table.value(last, "controller.y"), 0.5, 1e-6);
}

TEST(DerivativeOfARamp, ApproachesTheSlope) {
  e2e::CsvTable table = simulate_netlist("tests/components/blocks/netlists/derivative_ramp.yaml");
  const double slope = 0.5, T = 0.01;
  for (size_t r = 0; r < table.row_count(); ++r) {
    double t = table.time(r);
    ASSERT_NEAR(table.value(r, "derivative.y"), slope * (1 - std::exp(-t / T)), 1e-5)
        << "t = " << t;
  }
  EXPECT_NEAR(table.value_at(1.0, "derivative.y"), slope, 1e-6);
}

TEST(LimPIDLoop, SaturatesThenSettlesOnTheSetpointWithoutWindup) {
  e2e::CsvTable table = simulate_netlist("tests/components/blocks/netlists/limpid_loop.yaml");
  double largest_state = 0;
  for (size_t r = 0; r < table.row_count(); ++r) {
    ASSERT_LE(table.value(r, "controller.y"), 1.0 + 1e-9) << "t = " << table.time(r);
    ASSERT_GE(table.value(r, "controller.y"), -1.0 - 1e-9) << "t = " << table.time(r);
    largest_state = std::max(largest_state, std::fabs(table.value(r, "controller.xi")));
  }
  EXPECT_DOUBLE_EQ(table.value_at(0.1, "controller.y"), 1.0);  // k*0.8 = 4 is limited to 1
  // At rest the error is 0 and the plant needs y = 0.8 = k*xi, so xi = 0.16. The output is
  // saturated for about 1.5 s: a plain integrator would pass xi = 1 in that time, the
  // anti-windup keeps it of the order of its final value.
  EXPECT_LT(largest_state, 0.25);
  const size_t last = table.row_count() - 1;
  EXPECT_NEAR(table.value(last, "plant.y"), 0.8, 1e-5);
  EXPECT_NEAR(table.value(last, "controller.controlError"), 0.0, 1e-5);
  EXPECT_NEAR(table.value(last, "controller.xi"), 0.16, 1e-5);
}

}  // namespace
}  // namespace causeway::components::testing
