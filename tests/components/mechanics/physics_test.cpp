// Mechanical and electromechanical systems simulated end to end (netlist →
// pipeline → CSV), compared with analytic solutions and conservation laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/components/mechanics/mechanics_run.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(MassSpringDamperExample, FollowsTheAnalyticDampedSine) {
  e2e::CsvTable result = simulate_netlist("examples/mechanics/mass_spring_damper.yaml");
  ASSERT_EQ(result.row_count(), 5001u);
  const double x0 = 0.1, alpha = 1.0, w0 = 10.0, wd = std::sqrt(99.0);
  double largest_s = 0.0, largest_v = 0.0;
  for (size_t k = 0; k < result.row_count(); ++k) {
    double t = result.time(k), decay = std::exp(-alpha * t);
    double s = x0 * decay * (std::cos(wd * t) + alpha / wd * std::sin(wd * t));
    double v = -x0 * w0 * w0 / wd * decay * std::sin(wd * t);
    largest_s = std::max(largest_s, std::fabs(result.value(k, "mass.s") - s));
    largest_v = std::max(largest_v, std::fabs(result.value(k, "mass.v") - v));
  }
  EXPECT_LT(largest_s, 1e-5);
  EXPECT_LT(largest_v, 1e-4);
  // The first minimum, quoted in the example's header.
  EXPECT_NEAR(result.value_at(0.316, "mass.s"), -0.072924761, 2e-5);
  // The spring-damper's force is the mass's restoring force: f = c*s + d*v.
  size_t row = result.row_at(1.0);
  EXPECT_NEAR(result.value(row, "springDamper.f"),
              100.0 * result.value(row, "mass.s") + 2.0 * result.value(row, "mass.v"), 1e-6);
}

TEST(UndampedOscillator, ConservesEnergy) {
  e2e::CsvTable result =
      simulate_netlist("tests/components/mechanics/netlists/undamped_oscillator.yaml");
  ASSERT_GT(result.row_count(), 1000u);
  const double m = 2.0, c = 50.0, energy0 = 0.5 * c * 0.2 * 0.2;
  double largest_relative = 0.0;
  for (size_t k = 0; k < result.row_count(); ++k) {
    double v = result.value(k, "mass.v"), s_rel = result.value(k, "spring.s_rel");
    double energy = 0.5 * m * v * v + 0.5 * c * s_rel * s_rel;
    largest_relative = std::max(largest_relative, std::fabs(energy - energy0) / energy0);
  }
  EXPECT_LT(largest_relative, 1e-6);
  // And it oscillates at w0 = 5 rad/s: back at +0.2 m after one period.
  EXPECT_NEAR(result.value_at(2.0 * kPi / 5.0, "mass.s"), 0.2, 1e-4);
  EXPECT_NEAR(result.value_at(kPi / 5.0, "mass.s"), -0.2, 1e-4);
}

TEST(DCMotorLoadExample, ReachesTheSteadyStateOfTheMachineEquations) {
  e2e::CsvTable result = simulate_netlist("examples/mechanics/dc_motor_load.yaml");
  ASSERT_EQ(result.row_count(), 2001u);
  const double k = 95.0 / (1425.0 * 2.0 * kPi / 60.0), V = 100.0, Ra = 0.05, tau_load = 50.0;
  const double ia = tau_load / k, w = (V - Ra * ia) / k;
  size_t last = result.row_count() - 1;
  EXPECT_NEAR(result.value(last, "dcpm.ia"), ia, 1e-6 * ia);
  EXPECT_NEAR(result.value(last, "dcpm.wMechanical"), w, 1e-6 * w);
  EXPECT_NEAR(result.value(last, "load.w"), w, 1e-6 * w);
  EXPECT_NEAR(result.value(last, "dcpm.tauElectrical"), tau_load, 1e-5);
  EXPECT_NEAR(result.value(last, "dcpm.tauShaft"), tau_load, 1e-5);
  // From standstill: the starting current rises towards V/Ra while the speed is low.
  EXPECT_NEAR(result.value(0, "dcpm.wMechanical"), 0.0, 1e-12);
  EXPECT_GT(result.value_at(0.02, "dcpm.ia"), 2.0 * ia);
}

TEST(EmfMotor, RotationalEmfCircuitMatchesTheMachine) {
  e2e::CsvTable parts = simulate_netlist("tests/components/mechanics/netlists/emf_motor.yaml");
  e2e::CsvTable machine = simulate_netlist("examples/mechanics/dc_motor_load.yaml");
  ASSERT_EQ(parts.row_count(), machine.row_count());
  for (double t : {0.01, 0.05, 0.2, 2.0}) {
    EXPECT_NEAR(parts.value_at(t, "la.i"), machine.value_at(t, "dcpm.ia"), 1e-4) << t;
    EXPECT_NEAR(parts.value_at(t, "rotor.w"), machine.value_at(t, "dcpm.wMechanical"), 1e-4) << t;
  }
  // The EMF converts: v = k*w and flange.tau = -k*i.
  const double k = 2.0 / kPi;
  size_t row = parts.row_at(0.05);
  EXPECT_NEAR(parts.value(row, "emf.v"), k * parts.value(row, "rotor.w"), 1e-6);
  EXPECT_NEAR(parts.value(row, "emf.flange.tau"), -k * parts.value(row, "la.i"), 1e-6);
}

TEST(GearTrainExample, IdealGearKinematicsAndTorqueRatio) {
  e2e::CsvTable result = simulate_netlist("examples/mechanics/gear_train.yaml");
  ASSERT_EQ(result.row_count(), 1001u);
  const double ratio = 5.0, motor_a = 10.0 / (0.01 + 1.0 / 25.0);
  for (size_t k = 0; k < result.row_count(); k += 100) {
    double t = result.time(k);
    EXPECT_NEAR(result.value(k, "motor.phi"), ratio * result.value(k, "load.phi"), 1e-9) << t;
    EXPECT_NEAR(result.value(k, "motor.w"), motor_a * t, 1e-6 * (1.0 + motor_a * t)) << t;
    EXPECT_NEAR(result.value(k, "load.w"), motor_a / ratio * t, 1e-6 * (1.0 + motor_a * t)) << t;
    EXPECT_NEAR(result.value(k, "load.phi"), 0.5 * motor_a / ratio * t * t, 1e-6 * (1.0 + t * t))
        << t;
    EXPECT_NEAR(result.value(k, "motor.a"), motor_a, 1e-6 * motor_a) << t;
    // The gear multiplies the torque it passes on: 5*(10 - J1*a1) = 40 N.m.
    EXPECT_NEAR(result.value(k, "torqueSensor.tau"), ratio * (10.0 - 0.01 * motor_a), 1e-6) << t;
  }
}

TEST(RollingWheel, DistanceIsRadiusTimesAngle) {
  e2e::CsvTable result = simulate_netlist("tests/components/mechanics/netlists/rolling_wheel.yaml");
  ASSERT_EQ(result.row_count(), 201u);
  const double radius = 0.3, wheel_a = 3.0 / (0.5 + 10.0 * radius * radius);
  for (size_t k = 0; k < result.row_count(); k += 20) {
    double t = result.time(k);
    EXPECT_NEAR(result.value(k, "mass.s"), radius * result.value(k, "wheel.phi"), 1e-9) << t;
    EXPECT_NEAR(result.value(k, "mass.v"), radius * result.value(k, "wheel.w"), 1e-9) << t;
    EXPECT_NEAR(result.value(k, "wheel.phi"), 0.5 * wheel_a * t * t, 1e-6) << t;
    EXPECT_NEAR(result.value(k, "mass.a"), radius * wheel_a, 1e-6) << t;
  }
  // The contact force on the mass's side is -m*a (into the wheel's flangeT).
  EXPECT_NEAR(result.value(100, "contact.flangeT.f"), -10.0 * radius * wheel_a, 1e-6);
}

TEST(PositionExact, MassFollowsTheReferenceExactly) {
  e2e::CsvTable result =
      simulate_netlist("tests/components/mechanics/netlists/position_exact.yaml");
  ASSERT_EQ(result.row_count(), 201u);
  const double w = 2.0 * kPi;
  for (size_t k = 0; k < result.row_count(); k += 10) {
    double t = result.time(k);
    EXPECT_NEAR(result.value(k, "mass.s"), 0.1 * std::sin(w * t), 1e-8) << t;
    EXPECT_NEAR(result.value(k, "mass.v"), 0.1 * w * std::cos(w * t), 1e-6) << t;
    // The source pushes the mass: flange.f = -m*a (flow into the source).
    EXPECT_NEAR(result.value(k, "position.flange.f"), 2.0 * 0.1 * w * w * std::sin(w * t), 1e-5)
        << t;
  }
}

TEST(ElastoGapBounce, ElasticImpactOnlyDuringContact) {
  e2e::CsvTable result =
      simulate_netlist("tests/components/mechanics/netlists/elasto_gap_bounce.yaml");
  ASSERT_EQ(result.row_count(), 1501u);
  const double contact_time = kPi * std::sqrt(10.0 / 1e4), depth = std::sqrt(10.0 / 1e4);
  double deepest = 0.0;
  for (size_t k = 0; k < result.row_count(); ++k) {
    double t = result.time(k), s = result.value(k, "mass.s");
    deepest = std::min(deepest, s);
    if (t < 0.499 || t > 0.5 + contact_time + 1e-3) EXPECT_EQ(result.value(k, "gap.f"), 0.0) << t;
    if (s < -1e-4) EXPECT_LT(result.value(k, "gap.f"), 0.0) << t;  // it only pushes
  }
  EXPECT_NEAR(deepest, -depth, 1e-5);
  // In contact, the mass is a spring oscillator: v = -cos(w*(t - 0.5)), w = sqrt(c/m).
  for (double t : {0.52, 0.55, 0.58}) {
    size_t row = result.row_at(t);
    EXPECT_NEAR(result.value(row, "mass.v"), -std::cos(std::sqrt(1e3) * (result.time(row) - 0.5)),
                1e-4)
        << t;
  }
  EXPECT_NEAR(result.value_at(1.5, "mass.v"), 1.0, 1e-5);
  EXPECT_NEAR(result.value_at(1.5, "mass.s"), 1.5 - 0.5 - contact_time, 1e-4);
}

}  // namespace
}  // namespace causeway::components::testing
