// delay() and Blocks.Nonlinear.FixedDelay against exact solutions: a delayed
// sine, and a delay differential equation solved by the method of steps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/components/blocks/simulation.hpp"

namespace causeway::components::testing {
namespace {

TEST(FixedDelay, OutputIsTheInputDelayedAndTheStartValueBefore) {
  const e2e::CsvTable t = simulate_netlist("examples/blocks/fixed_delay.yaml");
  ASSERT_EQ(t.row_count(), 201u);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    const double expected = time < 0.3 ? 0.0 : 2 * std::sin(2 * std::numbers::pi * (time - 0.3));
    ASSERT_NEAR(t.value(r, "delay.y"), expected, 2e-6) << "t = " << time;
  }
  EXPECT_NEAR(t.value_at(0.4, "delay.y"), 1.1755705045849463, 1e-6);
}

TEST(Delay, DelayDifferentialEquationFollowsTheMethodOfSteps) {
  const SimulationRun run = run_netlist("tests/components/blocks/netlists/delay_equation.yaml");
  const e2e::CsvTable& t = run.table;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), x = t.value(r, "x");
    if (time <= 1) EXPECT_NEAR(x, 1 - time, 1e-7) << "t = " << time;
    else if (time <= 2) EXPECT_NEAR(x, 2 - 2 * time + (time * time - 1) / 2, 1e-7) << "t = " << time;
  }
  EXPECT_NEAR(t.value_at(3.0, "x"), -1.0 / 6.0, 1e-7);
  // The start's kink reappears at t0 + T and t0 + 2T: hit as time events.
  EXPECT_GE(run.result.events, 2);
}

}  // namespace
}  // namespace causeway::components::testing
