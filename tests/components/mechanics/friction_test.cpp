// Stick/slip friction (MSL 4.0's PartialFriction logic): MassWithStopAndFriction,
// BearingFriction and Brake simulated end to end with a row just before and
// after every event, against the analytic solutions of Coulomb friction:
// stuck below the static friction (v = 0 exactly), uniformly decelerated
// sliding that stops at v0*m/F_Coulomb and stays stuck, breakaway at the peak
// torque, an inelastic hard stop. The event counts guard against chattering.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/instantiate/instance.hpp"
#include "core/pipeline/pipeline.hpp"
#include "tests/components/mechanics/event_runs.hpp"
#include "tests/components/netlist_run.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {
namespace {

// --- Mechanics.Translational.Components.MassWithStopAndFriction ---

TEST(MassWithStopAndFriction, StaysStuckExactlyBelowTheStaticFriction) {
  // 10 N on a mass with f0_max = 1.001*(5 + 10) N: no motion at all.
  EventRun run = simulate("friction_stuck");
  const e2e::CsvTable& t = run.table;
  ASSERT_EQ(t.row_count(), 201u);
  for (size_t r = 0; r < t.row_count(); ++r) {
    ASSERT_EQ(t.value(r, "mass.v"), 0.0) << "t = " << t.time(r);
    ASSERT_EQ(t.value(r, "mass.s"), 0.0) << "t = " << t.time(r);
    ASSERT_EQ(t.value(r, "mass.a"), 0.0) << "t = " << t.time(r);
    ASSERT_NEAR(t.value(r, "mass.f"), 10.0, 1e-12)
        << "t = " << t.time(r);                                      // friction takes the push
    ASSERT_EQ(t.value(r, "mass.mode"), 0.0) << "t = " << t.time(r);  // Stuck
    ASSERT_EQ(t.value(r, "mass.locked"), 1.0) << "t = " << t.time(r);
  }
  EXPECT_EQ(run.events, 0);
}

TEST(MassWithStopAndFriction, BreaksAwayAndAcceleratesAgainstCoulombAndViscousFriction) {
  // 15 N from t0 = 0.5 s: m*a = F - F_Coulomb - F_prop*v with m = 2, F_Coulomb = 5, F_prop = 2.
  EventRun run = simulate("friction_breakaway");
  const e2e::CsvTable& t = run.table;
  const double t0 = 0.5, v_inf = 5.0, T = 1.0, m = 2.0;
  EXPECT_EQ(switch_time(t, "mass.mode", 0.0, 1.0), t0);  // Stuck -> Forward at the step itself
  double largest_v = 0.0, largest_s = 0.0, largest_a = 0.0;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), v = t.value(r, "mass.v");
    if (time < t0) {
      ASSERT_EQ(v, 0.0) << "t = " << time;
      ASSERT_EQ(t.value(r, "mass.s"), 0.0) << "t = " << time;
      continue;
    }
    const double x = time - t0;
    largest_v = std::max(largest_v, std::fabs(v - v_inf * (1.0 - std::exp(-x / T))));
    largest_s = std::max(
        largest_s, std::fabs(t.value(r, "mass.s") - v_inf * (x - T * (1.0 - std::exp(-x / T)))));
    if (t.value(r, "mass.mode") == 1.0)
      largest_a = std::max(largest_a, std::fabs(t.value(r, "mass.a") - (15.0 - 5.0 - 2.0 * v) / m));
  }
  EXPECT_LT(largest_v, 1e-6);
  EXPECT_LT(largest_s, 1e-6);
  EXPECT_LT(largest_a, 1e-7);  // a is algebraic: to the Newton tolerance of the steps
  EXPECT_NEAR(t.value(t.row_count() - 1, "mass.v"), v_inf * (1.0 - std::exp(-2.5)), 1e-6);
  EXPECT_LE(run.events, 4);
}

void expect_coast_to_rest(double v0, double m = 2.0, const std::string& netlist = "friction_coast") {
  // F_Coulomb = 6 N, no other force: decelerates at a = 6/m, stops at
  // v0*m/F_Coulomb (1 s for m = 2 kg) after s = v0^2*m/(2*F_Coulomb) (1.5 m).
  EventRun run = simulate(netlist, {{"v0", std::to_string(v0)}, {"m", std::to_string(m)}});
  const e2e::CsvTable& t = run.table;
  const double direction = v0 > 0 ? 1.0 : -1.0, deceleration = 6.0 / m;
  const double stop_time = std::fabs(v0) / deceleration, stop_s = direction * v0 * v0 / (2.0 * deceleration);
  size_t stop_row = 0;
  const double stopped = switch_time(t, "mass.mode", direction, 0.0, &stop_row);
  EXPECT_NEAR(stopped, stop_time, 1e-9);
  ASSERT_GT(stop_row, 0u);
  const double s_stop = t.value(stop_row, "mass.s");
  EXPECT_NEAR(s_stop, stop_s, 1e-6);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    if (r < stop_row) {  // sliding: uniform deceleration
      ASSERT_EQ(t.value(r, "mass.mode"), direction) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.v"), v0 - direction * deceleration * time, 1e-6) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.s"), v0 * time - direction * deceleration / 2 * time * time, 1e-6)
          << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.f"), direction * 6.0, 1e-12) << "t = " << time;
    } else {  // stuck for good
      ASSERT_EQ(t.value(r, "mass.mode"), 0.0) << "t = " << time;
      ASSERT_LT(std::fabs(t.value(r, "mass.v")), 1e-12) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.s"), s_stop, 1e-12) << "t = " << time;
      ASSERT_EQ(t.value(r, "mass.a"), 0.0) << "t = " << time;
      // f = sa is solved by Newton: zero to far below the 6 N it had.
      ASSERT_LT(std::fabs(t.value(r, "mass.f")), 1e-12) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 3);
}

TEST(MassWithStopAndFriction, SlidingMassStopsAtTheAnalyticTimeAndStaysStuck) {
  expect_coast_to_rest(3.0);
}

// m = 0.05 kg: in the sliding branch MSL's unit-free path parameter is
// sa = a + f0_max = -6/m + 6 = -114, far beyond the backward breakaway -6. The stop must try the locked
// branch at pre(mode) = Stuck before a start in either direction; reading
// the sliding solution alternated startForward and startBackward for ever.
TEST(MassWithStopAndFriction, LightMassStopsAndStaysStuckInBothDirections) {
  expect_coast_to_rest(3.0, 0.05);
  expect_coast_to_rest(-3.0, 0.05);
}

TEST(MassWithStopAndFriction, BackwardSlidingIsTheMirrorImage) { expect_coast_to_rest(-3.0); }

// The mode follows the solved initial velocity, not the start guess v = 0.
TEST(MassWithStopAndFriction, InitialEquationForTheVelocityStartsItSliding) {
  expect_coast_to_rest(3.0, 2.0, "friction_coast_initial");
}

TEST(MassWithStopAndFriction, HitsTheStopInelasticallyAndLeavesItWhenPulledBack) {
  // v0 = 3 m/s, a = -1 m/s2; the right end (s + L/2) reaches smax = 1 m at
  // t1 = 3 - sqrt(7.2) with v = sqrt(7.2); v := 0 there. From t = 1 s a -10 N
  // pull: a = -9 m/s2 away from the stop.
  EventRun run = simulate("friction_stop");
  const e2e::CsvTable& t = run.table;
  const double t1 = 3.0 - std::sqrt(7.2), v1 = std::sqrt(7.2);
  size_t after = 0;
  const double impact = switch_time(t, "mass.stopped", 0.0, 1.0, &after);
  EXPECT_NEAR(impact, t1, 1e-7);
  ASSERT_GT(after, 0u);
  EXPECT_NEAR(t.value(after - 1, "mass.v"), v1, 1e-7);  // just before the impact
  EXPECT_EQ(t.value(after, "mass.v"), 0.0);             // just after: reinit(v, 0)
  EXPECT_EQ(t.value(after, "mass.s"), 0.9);             // reinit(s, smax - L/2)
  double largest_s = 0.0;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), s = t.value(r, "mass.s");
    largest_s = std::max(largest_s, s);
    if (time > impact && time < 1.0) {  // resting at the stop
      ASSERT_EQ(s, 0.9) << "t = " << time;
      ASSERT_EQ(t.value(r, "mass.v"), 0.0) << "t = " << time;
    } else if (time > 1.0 + 1e-6) {  // pulled back, sliding backward
      ASSERT_EQ(t.value(r, "mass.mode"), -1.0) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.v"), -9.0 * (time - 1.0), 1e-7) << "t = " << time;
      ASSERT_NEAR(s, 0.9 - 4.5 * (time - 1.0) * (time - 1.0), 1e-7) << "t = " << time;
    }
  }
  EXPECT_LT(largest_s, 0.9 + 1e-12);  // never through the stop
  EXPECT_LE(run.events, 8);
}

TEST(MassWithStopAndFriction, IsHeldAtTheStopByAPushAndLeavesWhenItReverses) {
  // 20 N into smax = 1 m (L = 0.2 m): a = 15 m/s2 until s = 0.9 m at
  // t1 = sqrt(0.12) s; then stuck at the stop with f = 20 N until the push
  // turns to -20 N at t = 1 s: a = -15 m/s2 backward.
  EventRun run = simulate("friction_push_stop");
  const e2e::CsvTable& t = run.table;
  const double t1 = std::sqrt(0.12);
  size_t after = 0;
  const double impact = switch_time(t, "mass.stopped", 0.0, 1.0, &after);
  EXPECT_NEAR(impact, t1, 1e-7);
  ASSERT_GT(after, 0u);
  EXPECT_NEAR(t.value(after - 1, "mass.v"), 15.0 * t1, 1e-6);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), s = t.value(r, "mass.s");
    ASSERT_LT(s, 0.9 + 1e-12) << "t = " << time;
    if (r < after) {
      ASSERT_NEAR(s, 7.5 * time * time, 1e-6) << "t = " << time;
    } else if (time < 1.0) {  // pressed against the stop
      ASSERT_EQ(s, 0.9) << "t = " << time;
      ASSERT_EQ(t.value(r, "mass.v"), 0.0) << "t = " << time;
      ASSERT_EQ(t.value(r, "mass.mode"), 0.0) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.f"), 20.0, 1e-9) << "t = " << time;
    } else if (time > 1.0 + 1e-6) {
      ASSERT_EQ(t.value(r, "mass.mode"), -1.0) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.v"), -15.0 * (time - 1.0), 1e-6) << "t = " << time;
      ASSERT_NEAR(s, 0.9 - 7.5 * (time - 1.0) * (time - 1.0), 1e-6) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 6);
}

TEST(MassWithStopAndFriction, StickSlipBreaksAwayAtTheStaticFrictionOfTheStribeckCurve) {
  // examples/mechanics/stick_slip.yaml: a spring (c = 100 N/m) pulled at
  // 0.1 m/s drags the mass; every stuck phase ends when the spring force
  // reaches f0_max = 1.001*(F_Coulomb + F_Stribeck) = 15.015 N.
  EventRun run = simulate_path("examples/mechanics/stick_slip.yaml");
  const e2e::CsvTable& t = run.table;
  std::vector<double> breakaways, sticks, stick_force;
  for (size_t r = 1; r < t.row_count(); ++r) {
    if (t.time(r) != t.time(r - 1)) continue;
    const double before = t.value(r - 1, "block.mode"), now = t.value(r, "block.mode");
    if (before == 0.0 && now == 1.0) breakaways.push_back(t.time(r));
    if (before == 1.0 && now == 0.0) {
      sticks.push_back(t.time(r));
      stick_force.push_back(-t.value(r, "spring.f"));
    }
  }
  ASSERT_GE(breakaways.size(), 4u);
  ASSERT_GE(sticks.size(), 4u);
  EXPECT_NEAR(breakaways[0], 15.015 / 10.0, 1e-8);  // from a relaxed spring
  for (size_t k = 0; k + 1 < breakaways.size() && k < sticks.size(); ++k) {
    // Stuck from sticks[k]: the spring force grows at c*v_belt = 10 N/s up to 15.015 N.
    EXPECT_NEAR(breakaways[k + 1] - sticks[k], (15.015 - stick_force[k]) / 10.0, 1e-6) << k;
  }
  for (size_t r = 0; r < t.row_count(); ++r) {
    if (t.value(r, "block.locked") == 1.0) {
      ASSERT_EQ(t.value(r, "block.a"), 0.0) << "t = " << t.time(r);
      ASSERT_NEAR(t.value(r, "block.f"), -t.value(r, "spring.f"), 1e-7) << "t = " << t.time(r);
    }
  }
  // The same cycle repeats, with a few events per cycle: no chattering.
  EXPECT_NEAR(breakaways[2] - breakaways[1], breakaways[1] - breakaways[0], 1e-5);
  EXPECT_LT(run.events, 60);
}

// --- Mechanics.Rotational.Components.Brake ---

void expect_brake_stop(double w0, double J = 2.0) {
  // J free at w0 until the brake closes at t = 1 s with mu*cgeo*fn_max =
  // 0.4*0.1*100 = 4 N.m: stops at 1 + J*|w0|/4 (6 s for J = 2 kg.m2) after
  // phi = w0 + J*w0*|w0|/8 (35 rad).
  EventRun run = simulate("brake_stop", {{"w0", std::to_string(w0)}, {"J", std::to_string(J)}});
  const e2e::CsvTable& t = run.table;
  const double direction = w0 > 0 ? 1.0 : -1.0, deceleration = 4.0 / J;
  EXPECT_EQ(switch_time(t, "brake.mode", 2.0, direction), 1.0);  // Free -> sliding
  size_t stop_row = 0;
  const double stopped = switch_time(t, "brake.mode", direction, 0.0, &stop_row);
  EXPECT_NEAR(stopped, 1.0 + std::fabs(w0) / deceleration, 1e-9);
  ASSERT_GT(stop_row, 0u);
  EXPECT_NEAR(t.value(stop_row, "inertia.phi"), w0 + direction * w0 * w0 / (2.0 * deceleration), 1e-6);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    if (time < 1.0) {  // brake open: free
      ASSERT_EQ(t.value(r, "brake.free"), 1.0) << "t = " << time;
      ASSERT_EQ(t.value(r, "inertia.w"), w0) << "t = " << time;
      ASSERT_EQ(t.value(r, "brake.tau"), 0.0) << "t = " << time;
    } else if (r >= stop_row) {  // stuck for good
      ASSERT_EQ(t.value(r, "brake.locked"), 1.0) << "t = " << time;
      // w stays where the root finder put the stop: a time error of about
      // 1e-14 s times the deceleration.
      ASSERT_LT(std::fabs(t.value(r, "inertia.w")), 1e-12 * std::max(1.0, deceleration)) << "t = " << time;
      ASSERT_LT(std::fabs(t.value(r, "brake.tau")), 1e-12) << "t = " << time;
    } else if (time > 1.0) {  // braking
      ASSERT_NEAR(t.value(r, "inertia.w"), w0 - direction * deceleration * (time - 1.0), 1e-6)
          << "t = " << time;
      ASSERT_NEAR(t.value(r, "brake.tau"), direction * 4.0, 1e-12) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 3);
}

TEST(Brake, StopsASpinningInertiaAtTheAnalyticTime) { expect_brake_stop(10.0); }

TEST(Brake, StopsABackwardSpinningInertiaAtTheAnalyticTime) { expect_brake_stop(-10.0); }

// J = 0.1 and 0.01 kg.m2: tau0/J is 40 to 400 times the peak torque (see the
// light mass above); the stop must still lock at once, in both directions.
TEST(Brake, StopsASmallInertiaAndLocksInBothDirections) {
  for (double J : {0.1, 0.01}) {
    SCOPED_TRACE("J = " + std::to_string(J));
    expect_brake_stop(10.0, J);
    expect_brake_stop(-10.0, J);
  }
}

TEST(Brake, ExampleSpinsUpFreeAndBrakesToAStopAtTheAnalyticTime) {
  // examples/mechanics/brake_stop.yaml: 10 N.m on J = 1 kg.m2 for 2 s with the
  // brake open, then a 4 N.m brake: stops at 2 + 20/4 = 7 s, phi = 70 rad.
  EventRun run = simulate_path("examples/mechanics/brake_stop.yaml");
  const e2e::CsvTable& t = run.table;
  EXPECT_EQ(switch_time(t, "brake.mode", 2.0, 1.0), 2.0);
  size_t stop_row = 0;
  EXPECT_NEAR(switch_time(t, "brake.mode", 1.0, 0.0, &stop_row), 7.0, 1e-9);
  ASSERT_GT(stop_row, 0u);
  EXPECT_NEAR(t.value(stop_row, "flywheel.phi"), 70.0, 1e-6);
  EXPECT_NEAR(t.value_at(2.0, "flywheel.w"), 20.0, 1e-9);
  EXPECT_NEAR(t.value_at(4.5, "flywheel.w"), 10.0, 1e-6);
  EXPECT_NEAR(t.value_at(4.5, "brake.lossPower"), 40.0, 1e-5);  // tau*w
  const size_t last = t.row_count() - 1;
  EXPECT_EQ(t.value(last, "brake.locked"), 1.0);
  EXPECT_LT(std::fabs(t.value(last, "flywheel.w")), 1e-12);
  EXPECT_NEAR(t.value(last, "flywheel.phi"), 70.0, 1e-6);
  EXPECT_LE(run.events, 3);
}

// --- Mechanics.Rotational.Components.BearingFriction ---

TEST(BearingFriction, HoldsUntilThePeakTorqueThenSlidesAgainstItsTable) {
  // Drive torque = t on J = 0.5 kg.m2; tau_pos(0) = 2 N.m, peak = 1.5: stuck
  // until t = 3 s; then J*der(w) = t - 2 - 0.25*w, so w = 4*t - 16 + 4*exp(-(t - 3)/2).
  EventRun run = simulate("bearing_breakaway");
  const e2e::CsvTable& t = run.table;
  EXPECT_NEAR(switch_time(t, "bearing.mode", 0.0, 1.0), 3.0, 1e-9);
  double largest_w = 0.0;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), w = t.value(r, "inertia.w");
    if (t.value(r, "bearing.mode") == 0.0) {
      ASSERT_LE(time, 3.0 + 1e-9);
      ASSERT_EQ(w, 0.0) << "t = " << time;
      ASSERT_NEAR(t.value(r, "bearing.tau"), t.value(r, "drive.tau"), 1e-12) << "t = " << time;
    } else {
      ASSERT_GE(time, 3.0 - 1e-9);
      largest_w = std::max(
          largest_w, std::fabs(w - (4.0 * time - 16.0 + 4.0 * std::exp(-(time - 3.0) / 2.0))));
      // tau is an algebraic unknown: the law holds to the Newton tolerance,
      // relative to |tau| of 2 to 3.5 N.m at rtol = 1e-8.
      ASSERT_NEAR(t.value(r, "bearing.tau"), 2.0 + 0.25 * w, 3e-8) << "t = " << time;
    }
  }
  EXPECT_LT(largest_w, 1e-6);
  EXPECT_LE(run.events, 3);
}

// w' = (2*sin(pi*t) - 1 - 0.2*w)/J with J = 1 (forward sliding), integrated
// by classical Runge-Kutta from (t0, 0) until w returns to 0; returns that
// time and fills w at `probe`.
double forward_slide_end(double t0, double probe, double* w_at_probe) {
  auto rate = [](double time, double w) { return 2.0 * std::sin(M_PI * time) - 1.0 - 0.2 * w; };
  const double h = 1e-5;
  double time = t0, w = 0.0;
  for (;;) {
    const double k1 = rate(time, w), k2 = rate(time + h / 2, w + h / 2 * k1);
    const double k3 = rate(time + h / 2, w + h / 2 * k2), k4 = rate(time + h, w + h * k3);
    const double next = w + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (time <= probe && probe < time + h) *w_at_probe = w + (next - w) * (probe - time) / h;
    if (next <= 0.0 && time > t0) return time + h * w / (w - next);
    w = next;
    time += h;
  }
}

TEST(BearingFriction, ExampleSticksAndSlipsInBothDirections) {
  // examples/mechanics/bearing_friction.yaml: drive 2*sin(pi*t) N.m, static
  // friction 1.5 N.m, sliding friction 1 + 0.2*|w| N.m, J = 1 kg.m2.
  EventRun run = simulate_path("examples/mechanics/bearing_friction.yaml");
  const e2e::CsvTable& t = run.table;
  const double breakaway = std::asin(0.75) / M_PI;  // 2*sin(pi*t) = 1.5
  double w_probe = 0.0;
  const double slide_end = forward_slide_end(breakaway, 0.7, &w_probe);
  std::vector<std::pair<double, double>> modes;  // (time, new mode)
  for (size_t r = 1; r < t.row_count(); ++r)
    if (t.time(r) == t.time(r - 1) && t.value(r, "bearing.mode") != t.value(r - 1, "bearing.mode"))
      modes.emplace_back(t.time(r), t.value(r, "bearing.mode"));
  // Stuck -> Forward -> Stuck -> Backward -> Stuck -> Forward ..., period 2 s.
  ASSERT_GE(modes.size(), 8u);
  for (size_t k = 0; k < 8; ++k) {
    const double period = static_cast<double>(k / 4) * 2.0;
    const double expected[4][2] = {
        {breakaway, 1.0}, {slide_end, 0.0}, {1.0 + breakaway, -1.0}, {1.0 + slide_end, 0.0}};
    EXPECT_NEAR(modes[k].first, period + expected[k % 4][0], 1e-6) << k;
    EXPECT_EQ(modes[k].second, expected[k % 4][1]) << k;
  }
  EXPECT_NEAR(t.value_at(0.7, "flywheel.w"), w_probe, 1e-6);
  EXPECT_NEAR(t.value_at(1.7, "flywheel.w"), -w_probe, 1e-6);
  for (size_t r = 0; r < t.row_count(); ++r) {
    if (t.value(r, "bearing.mode") != 0.0) continue;
    ASSERT_LT(std::fabs(t.value(r, "flywheel.w")), 1e-12) << "t = " << t.time(r);
    ASSERT_NEAR(t.value(r, "bearing.tau"), t.value(r, "torque.y"), 1e-7) << "t = " << t.time(r);
  }
  EXPECT_LT(run.events, 60);
}

}  // namespace
}  // namespace causeway::components::testing
