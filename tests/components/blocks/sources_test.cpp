// Blocks.Sources: ExpSine, Ramp, KinematicPTP and KinematicPTP2 against their
// closed forms, evaluated through ComponentHarness.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

TEST(ExpSine, IsADampedSineAfterStartTime) {
  ComponentHarness h("Blocks.Sources.ExpSine");
  EXPECT_EQ(h.parameter("damping").unit, "1/s");
  const double amplitude = 2, f = 3, phase = 0.4, damping = 1.5, offset = -1, start = 0.2;
  h.set("amplitude", amplitude);
  h.set("f", f);
  h.set("phase", phase);
  h.set("damping", damping);
  h.set("offset", offset);
  h.set("startTime", start);
  for (double t : {0.2, 0.35, 1.9}) {
    double tau = t - start;
    h.set("y", offset + amplitude * std::exp(-damping * tau) *
                            std::sin(2 * std::numbers::pi * f * tau + phase));
    EXPECT_NEAR(h.max_residual(t), 0.0, 1e-14) << "t = " << t;
  }
  h.set("y", offset);
  EXPECT_EQ(h.max_residual(0.1), 0.0);
}

TEST(Ramp, RisesLinearlyOverItsDuration) {
  ComponentHarness h("Blocks.Sources.Ramp");
  h.set("height", 4.0);
  h.set("duration", 2.0);
  h.set("offset", 1.0);
  h.set("startTime", 0.5);
  struct Case {
    double t, y;
  };
  for (Case c : {Case{0.0, 1.0}, Case{0.5, 1.0}, Case{1.0, 2.0}, Case{2.4, 4.8}, Case{2.5, 5.0},
                 Case{9.0, 5.0}}) {
    h.set("y", c.y);
    EXPECT_NEAR(h.max_residual(c.t), 0.0, 1e-14) << "t = " << c.t;
  }
}

struct Motion {
  double t, q, qd, qdd;
};

// deltaq = 2, qd_max = qdd_max = 1: accelerate 1 s, coast 1 s at qd = 1,
// decelerate 1 s (a constant-velocity phase).
const Motion kTrapezoid[] = {
    {0.5, 0.125, 0.5, 1.0}, {1.5, 1.0, 1.0, 0.0}, {2.5, 1.875, 0.5, -1.0}, {4.0, 2.0, 0.0, 0.0}};
// deltaq = 1, qd_max = 2, qdd_max = 1: the peak velocity 1 stays below qd_max
// (no constant-velocity phase, noWphase).
const Motion kTriangle[] = {{0.5, 0.125, 0.5, 1.0}, {1.5, 0.875, 0.5, -1.0}, {3.0, 1.0, 0.0, 0.0}};

TEST(KinematicPTP, OutputsTheAccelerationOfTheFastestMove) {
  ComponentHarness h("Blocks.Sources.KinematicPTP");
  h.set("deltaq", 2.0);
  h.set("startTime", 1.0);
  for (const Motion& m : kTrapezoid) {
    h.set("y", m.qdd);
    EXPECT_NEAR(h.max_residual(1.0 + m.t), 0.0, 1e-12) << "t = " << m.t;
  }
  h.set("y", 0.0);
  EXPECT_EQ(h.max_residual(0.5), 0.0);
  h.set("deltaq", -1.0);  // moving backwards: the acceleration changes sign
  h.set("qd_max", 2.0);
  for (const Motion& m : kTriangle) {
    h.set("y", -m.qdd);
    EXPECT_NEAR(h.max_residual(1.0 + m.t), 0.0, 1e-12) << "t = " << m.t;
  }
}

TEST(KinematicPTP2, OutputsPositionVelocityAndAcceleration) {
  ComponentHarness h("Blocks.Sources.KinematicPTP2");
  h.set("q_begin", 0.5);
  h.set("q_end", 2.5);
  for (const Motion& m : kTrapezoid) {
    h.set("q", 0.5 + m.q);
    h.set("qd", m.qd);
    h.set("qdd", m.qdd);
    EXPECT_NEAR(h.max_residual(m.t), 0.0, 1e-12) << "t = " << m.t;
  }
  h.set("q_end", 1.5);
  h.set("qd_max", 2.0);
  for (const Motion& m : kTriangle) {
    h.set("q", 0.5 + m.q);
    h.set("qd", m.qd);
    h.set("qdd", m.qdd);
    EXPECT_NEAR(h.max_residual(m.t), 0.0, 1e-12) << "t = " << m.t;
  }
  h.set("q_end", 0.5);  // no distance: the axis rests
  h.set("q", 0.5);
  h.set("qd", 0.0);
  h.set("qdd", 0.0);
  EXPECT_EQ(h.max_residual(0.3), 0.0);
}

}  // namespace
}  // namespace causeway::components::testing
