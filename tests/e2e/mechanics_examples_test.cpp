// End-to-end: examples/mechanics/pid_speed_control.yaml against its stated
// behaviour: uniform acceleration at the torque limit, the setpoint held with
// zero steady-state error, and the load taken over by the integrator.
#include <gtest/gtest.h>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

TEST(PidSpeedControlExample, SaturatesThenHoldsTheSetpointAgainstTheLoad) {
  auto run = simulate("examples/mechanics/pid_speed_control.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& t = run.table;
  // Saturated at yMax = 20 N.m on J = 0.5 kg.m2: w = 40 t.
  for (double time : {0.5, 1.0, 2.0}) {
    EXPECT_NEAR(t.value_at(time, "inertia.w"), 40 * time, 1e-6) << time;
    EXPECT_DOUBLE_EQ(t.value_at(time, "controller.y"), 20.0) << time;
  }
  // Before the load: the setpoint with no drive torque needed.
  EXPECT_NEAR(t.value_at(4.9, "inertia.w"), 100.0, 0.1);
  // The load of 10 N.m pulls the speed down, then the integrator takes over.
  EXPECT_LT(t.value_at(5.5, "inertia.w"), 99.0);
  EXPECT_NEAR(t.value_at(10, "inertia.w"), 100.0, 1e-3);
  EXPECT_NEAR(t.value_at(10, "controller.y"), 10.0, 1e-3);
}

}  // namespace
}  // namespace causeway::e2e
