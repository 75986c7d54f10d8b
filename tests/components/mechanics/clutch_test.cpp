// Clutches and the translational friction elements, simulated end to end
// with a row just before and after every event, against hand-computed
// solutions of Coulomb friction: Rotational.Components.Clutch (lock time
// J*w0/(mu*cgeo*fn_max), two inertias meeting at the momentum-conserving
// speed, breakaway at peak*tau0), OneWayClutch (freewheel and clutch),
// Translational.Components.SupportFriction and Brake; and MSL's
// Rotational.Examples.CoupledClutches and Translational.Examples.Friction
// (examples/mechanics/msl_*.yaml) against the switching times that follow
// from their inputs, the angular momentum balance and an independent
// fixed-step simulation of the clutch logic.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/instantiate/instance.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/print.hpp"
#include "tests/components/component_harness.hpp"
#include "tests/components/mechanics/event_runs.hpp"
#include "tests/components/netlist_run.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kPi = std::numbers::pi;

// Every event instant at which `column` changes, with the values before and after.
struct Switch {
  double time, from, to;
};
std::vector<Switch> switches(const e2e::CsvTable& table, const std::string& column) {
  std::vector<Switch> result;
  for (size_t r = 1; r < table.row_count(); ++r)
    if (table.time(r) == table.time(r - 1) && table.value(r - 1, column) != table.value(r, column))
      result.push_back({table.time(r), table.value(r - 1, column), table.value(r, column)});
  return result;
}

// --- Mechanics.Rotational.Components.Clutch ---

void expect_clutch_stop(double w0, double J) {
  // Sliding torque mu*cgeo*fn_max = 0.4*0.1*100 = 4 N.m against the motion:
  // stops at J*|w0|/4 after phi = J*w0*|w0|/8 and stays locked.
  EventRun run = simulate("clutch_stop", {{"w0", std::to_string(w0)}, {"J", std::to_string(J)}});
  const e2e::CsvTable& t = run.table;
  const double direction = w0 > 0 ? 1.0 : -1.0, deceleration = 4.0 / J;
  const double t_stop = std::fabs(w0) / deceleration;
  // w_rel = flange_b.phi' - flange_a.phi' = -w: the clutch slides backward for w0 > 0.
  const double sliding_mode = -direction;
  size_t stop_row = 0;
  EXPECT_NEAR(switch_time(t, "clutch.mode", sliding_mode, 0.0, &stop_row), t_stop, 1e-9);
  ASSERT_GT(stop_row, 0u);
  EXPECT_NEAR(t.value(stop_row, "inertia.phi"), direction * w0 * w0 / (2.0 * deceleration), 1e-6);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    if (r < stop_row) {
      ASSERT_EQ(t.value(r, "clutch.mode"), sliding_mode) << "t = " << time;
      ASSERT_NEAR(t.value(r, "inertia.w"), w0 - direction * deceleration * time, 1e-6)
          << "t = " << time;
      // tau = flange_b.tau: the fixed flange is dragged along the motion.
      ASSERT_NEAR(t.value(r, "clutch.tau"), -direction * 4.0, 1e-12) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.lossPower"), 4.0 * std::fabs(t.value(r, "inertia.w")), 1e-9)
          << "t = " << time;
    } else {
      ASSERT_EQ(t.value(r, "clutch.locked"), 1.0) << "t = " << time;
      ASSERT_LT(std::fabs(t.value(r, "inertia.w")), 1e-12 * std::max(1.0, deceleration))
          << "t = " << time;
      ASSERT_LT(std::fabs(t.value(r, "clutch.tau")), 1e-12) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 3);
}

TEST(Clutch, StopsAnInertiaAgainstAFixedFlangeAtJw0OverMuCgeoFn) {
  expect_clutch_stop(10.0, 2.0);   // 5 s
  expect_clutch_stop(-10.0, 2.0);  // mirrored: forward sliding
}

// J = 0.05 kg.m2: tau0/J = 80 rad/s2 against a peak of 4.8 N.m, the hard
// case of MSL's friction logic; the clutch must lock at once in both directions.
TEST(Clutch, LocksALightInertiaInBothDirections) {
  expect_clutch_stop(10.0, 0.05);
  expect_clutch_stop(-10.0, 0.05);
}

TEST(Clutch, CouplesTwoInertiasAtTheMomentumConservingSpeed) {
  EventRun run = simulate("clutch_couple");
  const e2e::CsvTable& t = run.table;
  // Open until 0.5 s (Free), then sliding backward (w_rel = w2 - w1 < 0).
  EXPECT_EQ(switch_time(t, "clutch.mode", 2.0, -1.0), 0.5);
  size_t lock_row = 0;
  EXPECT_NEAR(switch_time(t, "clutch.mode", -1.0, 0.0, &lock_row), 3.5, 1e-9);
  ASSERT_GT(lock_row, 0u);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), w1 = t.value(r, "J1.w"), w2 = t.value(r, "J2.w");
    ASSERT_NEAR(2.0 * w1 + 3.0 * w2, 20.0, 1e-9) << "t = " << time;  // angular momentum
    if (time < 0.5) {
      ASSERT_EQ(w1, 10.0) << "t = " << time;
      ASSERT_EQ(w2, 0.0) << "t = " << time;
      ASSERT_EQ(t.value(r, "clutch.tau"), 0.0) << "t = " << time;
    } else if (r < lock_row && time > 0.5) {
      ASSERT_NEAR(w1, 10.0 - 2.0 * (time - 0.5), 1e-7) << "t = " << time;
      ASSERT_NEAR(w2, 4.0 / 3.0 * (time - 0.5), 1e-7) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), -4.0, 1e-12) << "t = " << time;
    } else if (r >= lock_row) {
      ASSERT_EQ(t.value(r, "clutch.locked"), 1.0) << "t = " << time;
      ASSERT_NEAR(w1, 4.0, 1e-9) << "t = " << time;
      ASSERT_NEAR(w2, 4.0, 1e-9) << "t = " << time;
      ASSERT_LT(std::fabs(t.value(r, "clutch.tau")), 1e-9) << "t = " << time;
    }
  }
  // The kinetic energy lost, 100 J - 40 J, heated the 1 J/K capacitor from 300 K.
  EXPECT_NEAR(t.value(t.row_count() - 1, "heat.T"), 360.0, 1e-5);
  EXPECT_LE(run.events, 4);
}

TEST(Clutch, BreaksLooseWhenTheTransmittedTorqueExceedsPeakTimesTau0) {
  EventRun run = simulate("clutch_breakaway");
  const e2e::CsvTable& t = run.table;
  // Locked, the clutch carries half the ramp 10*t: tau = -5*t (flange_b.tau
  // = -J2*der(w2)); it breaks at 5*t = peak*tau0 = 1.2*4.
  size_t slip_row = 0;
  const double t_break = 0.96;
  EXPECT_NEAR(switch_time(t, "clutch.mode", 0.0, -1.0, &slip_row), t_break, 1e-9);
  ASSERT_GT(slip_row, 0u);
  const double w_break = 2.5 * t_break * t_break;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), w1 = t.value(r, "J1.w"), w2 = t.value(r, "J2.w");
    ASSERT_NEAR(w1 + w2, 5.0 * time * time, 1e-7) << "t = " << time;  // momentum: integral of 10*t
    if (r < slip_row) {
      ASSERT_EQ(t.value(r, "clutch.locked"), 1.0) << "t = " << time;
      ASSERT_NEAR(w1, 2.5 * time * time, 1e-7) << "t = " << time;
      ASSERT_NEAR(w2, w1, 1e-9) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), -5.0 * time, 1e-7) << "t = " << time;
    } else {
      const double x = time - t_break;
      ASSERT_NEAR(w2, w_break + 4.0 * x, 1e-6) << "t = " << time;
      ASSERT_NEAR(w1, w_break + 5.0 * (time * time - t_break * t_break) - 4.0 * x, 1e-6)
          << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), -4.0, 1e-12) << "t = " << time;
    }
  }
  EXPECT_EQ(t.value(t.row_count() - 1, "clutch.mode"), -1.0);
  EXPECT_LE(run.events, 4);
}

// --- Mechanics.Rotational.Components.OneWayClutch ---

TEST(OneWayClutch, DisengagedItIsAFreewheelThatLocksWhenTheDriverCatchesUp) {
  EventRun run = simulate_path("examples/mechanics/one_way_clutch_freewheel.yaml");
  const e2e::CsvTable& t = run.table;
  size_t lock_row = 0;
  EXPECT_NEAR(switch_time(t, "clutch.locked", 0.0, 1.0, &lock_row), 5.0, 1e-9);
  ASSERT_GT(lock_row, 0u);
  size_t release_row = 0;
  EXPECT_EQ(switch_time(t, "clutch.locked", 1.0, 0.0, &release_row), 8.0);
  ASSERT_GT(release_row, lock_row);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), w1 = t.value(r, "J1.w"), w2 = t.value(r, "J2.w");
    ASSERT_GE(t.value(r, "clutch.w_rel"), -1e-9) << "t = " << time;  // only w_rel >= 0
    if (r < lock_row) {  // overrunning: no torque at all
      ASSERT_NEAR(w1, 2.0 * time, 1e-9) << "t = " << time;
      ASSERT_EQ(w2, 10.0) << "t = " << time;
      ASSERT_EQ(t.value(r, "clutch.tau"), 0.0) << "t = " << time;
    } else if (r < release_row) {  // driving both
      ASSERT_NEAR(w1, 10.0 + (time - 5.0), 1e-7) << "t = " << time;
      ASSERT_NEAR(w2, w1, 1e-9) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), -1.0, 1e-9) << "t = " << time;
      ASSERT_EQ(t.value(r, "clutch.lossPower"), 0.0) << "t = " << time;
    } else {  // J2 overruns at 13 rad/s, J1 slows at 2 rad/s2
      ASSERT_NEAR(w2, 13.0, 1e-7) << "t = " << time;
      ASSERT_NEAR(w1, 13.0 - 2.0 * (time - 8.0), 1e-7) << "t = " << time;
      ASSERT_EQ(t.value(r, "clutch.tau"), 0.0) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 8);
}

TEST(OneWayClutch, EngagedItSlidesToRestHoldsBackwardAndBreaksAwayForward) {
  EventRun run = simulate("one_way_engaged");
  const e2e::CsvTable& t = run.table;
  size_t lock_row = 0;
  EXPECT_NEAR(switch_time(t, "clutch.locked", 0.0, 1.0, &lock_row), 5.0, 1e-9);
  ASSERT_GT(lock_row, 0u);
  size_t slip_row = 0;
  EXPECT_EQ(switch_time(t, "clutch.locked", 1.0, 0.0, &slip_row), 7.0);
  ASSERT_GT(slip_row, lock_row);
  const double phi_stop = 10.0 * 5.0 - 1.0 * 25.0;  // w0*t - (4/2)/2*t^2 at t = 5 s
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), w = t.value(r, "J2.w");
    if (r < lock_row) {  // sliding forward against 4 N.m
      ASSERT_NEAR(w, 10.0 - 2.0 * time, 1e-7) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), 4.0, 1e-12) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.lossPower"), 4.0 * w, 1e-9) << "t = " << time;
    } else if (r < slip_row) {  // stuck: pushed backward, or forward below 4.4 N.m
      ASSERT_LT(std::fabs(w), 1e-9) << "t = " << time;
      ASSERT_NEAR(t.value(r, "J2.phi"), phi_stop, 1e-6) << "t = " << time;
      const double expected_tau = time < 6.0 ? 0.0 : time < 6.5 ? -10.0 : 4.2;  // the load
      if (time != 6.0 && time != 6.5) {
        ASSERT_NEAR(t.value(r, "clutch.tau"), expected_tau, 1e-9) << "t = " << time;
      }
    } else {  // broken loose by 6 N.m > peak*tau0 = 4.4 N.m
      ASSERT_NEAR(w, (time - 7.0), 1e-7) << "t = " << time;
      ASSERT_NEAR(t.value(r, "clutch.tau"), 4.0, 1e-12) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 8);
}

// --- Mechanics.Translational.Components.SupportFriction and Brake ---

TEST(SupportFriction, BreaksAwayAtPeakTimesFposZeroAndFollowsTheTableSlope) {
  EventRun run = simulate("support_friction_breakaway");
  const e2e::CsvTable& t = run.table;
  size_t slip_row = 0;
  EXPECT_NEAR(switch_time(t, "friction.mode", 0.0, 1.0, &slip_row), 0.75, 1e-9);
  ASSERT_GT(slip_row, 0u);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), v = t.value(r, "mass.v");
    ASSERT_EQ(t.value(r, "friction.s_a"), t.value(r, "mass.s") + 0.0) << "t = " << time;
    ASSERT_EQ(t.value(r, "friction.s_b"), t.value(r, "friction.s_a")) << "t = " << time;
    if (r < slip_row) {
      ASSERT_EQ(v, 0.0) << "t = " << time;
      ASSERT_NEAR(t.value(r, "friction.f"), 10.0 * time, 1e-9) << "t = " << time;
    } else {
      ASSERT_NEAR(v, 5.0 * time - 5.0 + 1.25 * std::exp(-2.0 * (time - 0.75)), 1e-6)
          << "t = " << time;
      ASSERT_NEAR(t.value(r, "friction.f"), 5.0 + 2.0 * v, 1e-9) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 4);
}

void expect_translational_brake_stop(double v0) {
  // Free until 0.5 s; then 6 N against the motion: stops at 1.5 s, 3 m away.
  EventRun run = simulate_path("examples/mechanics/translational_brake_stop.yaml",
                               {{"v0", std::to_string(v0)}});
  const e2e::CsvTable& t = run.table;
  const double direction = v0 > 0 ? 1.0 : -1.0;
  EXPECT_EQ(switch_time(t, "brake.mode", 2.0, direction), 0.5);
  size_t stop_row = 0;
  EXPECT_NEAR(switch_time(t, "brake.mode", direction, 0.0, &stop_row), 1.5, 1e-9);
  ASSERT_GT(stop_row, 0u);
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), v = t.value(r, "mass.v");
    // The support takes the brake force: support.f = -flange_a.f - flange_b.f = -f.
    ASSERT_NEAR(t.value(r, "brake.support.f"), -t.value(r, "brake.f"), 1e-12) << "t = " << time;
    if (time < 0.5) {
      ASSERT_EQ(v, v0) << "t = " << time;
      ASSERT_EQ(t.value(r, "brake.f"), 0.0) << "t = " << time;
    } else if (r < stop_row && time > 0.5) {
      ASSERT_NEAR(v, v0 - direction * 3.0 * (time - 0.5), 1e-7) << "t = " << time;
      ASSERT_NEAR(t.value(r, "brake.f"), direction * 6.0, 1e-12) << "t = " << time;
      ASSERT_NEAR(t.value(r, "brake.mu"), direction * 0.4, 1e-15) << "t = " << time;
    } else if (r >= stop_row) {
      ASSERT_EQ(t.value(r, "brake.locked"), 1.0) << "t = " << time;
      ASSERT_LT(std::fabs(v), 1e-12) << "t = " << time;
      ASSERT_NEAR(t.value(r, "mass.s"), direction * 3.0, 1e-6) << "t = " << time;
    }
  }
  EXPECT_LE(run.events, 4);
}

TEST(TranslationalBrake, StopsAMovingMassAtMv0OverMuCgeoFn) {
  expect_translational_brake_stop(3.0);
  expect_translational_brake_stop(-3.0);
}

// --- Modelica.Mechanics.Rotational.Examples.CoupledClutches ---

// An independent fixed-step simulation of the drive train with MSL's clutch
// logic: a sliding clutch transmits 10*f_normalized N.m against its slip, in
// the direction fixed at the start of each step (the mode); locked clutches
// join their inertias into one body (speeds merged with the momentum kept)
// and unlock, sliding the way they are pushed, when the torque they carry
// exceeds peak*tau0; a sliding clutch locks where its slip changes sign,
// unless it could not carry the torque that locking asks of it (MSL: stuck,
// then startForward/startBackward in the same event). Midpoint steps within
// a configuration. Returns the lock/release instants and the final speeds.
struct DriveTrainReference {
  std::array<std::vector<double>, 3> lock_times, release_times;
  std::array<double, 4> w{};
};

DriveTrainReference coupled_clutches_reference(double t_end, double h) {
  DriveTrainReference ref;
  std::array<double, 4>& w = ref.w;
  w = {10.0, 0.0, 0.0, 0.0};
  std::array<bool, 3> locked{false, false, false};
  std::array<double, 3> direction{};   // sign of the slip w[k+1] - w[k] while sliding
  auto normal = [](int k, double t) {  // f_normalized of clutch k
    if (k == 0) return std::cos(2 * kPi * 0.2 * t);
    return t >= (k == 1 ? 0.4 : 0.9) ? 1.0 : 0.0;
  };
  // The bodies: maximal runs first..last of inertias joined by locked clutches.
  auto body_of = [&](int i) {
    int first = i, last = i;
    while (first > 0 && locked[first - 1]) --first;
    while (last < 3 && locked[last]) ++last;
    return std::pair<int, int>{first, last};
  };
  // Accelerations in the current configuration, and the torque each locked
  // clutch carries from its left to its right inertia.
  auto accelerations = [&](double t, std::array<double, 3>* carried) {
    std::array<double, 4> applied{10.0 * std::sin(10 * kPi * t), 0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      const double fn = normal(k, t);
      if (locked[k] || fn <= 0) continue;
      applied[k] += 10.0 * fn * direction[k];  // the slower side is dragged along
      applied[k + 1] -= 10.0 * fn * direction[k];
    }
    std::array<double, 4> a{};
    for (int first = 0; first < 4;) {
      const auto [from, last] = body_of(first);
      double sum = 0;
      for (int i = from; i <= last; ++i) sum += applied[i];
      const double body_a = sum / (last - from + 1);  // J = 1 kg.m2 each
      double through = 0;
      for (int i = from; i <= last; ++i) {
        a[i] = body_a;
        through += applied[i] - body_a;
        if (i < last && carried) (*carried)[i] = through;
      }
      first = last + 1;
    }
    return a;
  };
  auto too_much = [&](int k, double t, const std::array<double, 3>& carried) {
    const double fn = normal(k, t);
    return fn <= 0 || std::fabs(carried[k]) > 1.1 * 10.0 * fn;
  };
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int n = 0; n < steps; ++n) {
    const double t = n * h;
    std::array<double, 3> carried{};
    accelerations(t, &carried);
    for (int k = 0; k < 3; ++k)
      if (locked[k] && too_much(k, t, carried)) {
        locked[k] = false;
        direction[k] = carried[k] > 0 ? -1.0 : 1.0;  // the right side falls behind
        ref.release_times[k].push_back(t);
      }
    std::array<double, 3> slip_before{};
    for (int k = 0; k < 3; ++k) {
      slip_before[k] = w[k + 1] - w[k];
      if (!locked[k] && slip_before[k] != 0) direction[k] = slip_before[k] > 0 ? 1.0 : -1.0;
    }
    const std::array<double, 4> w_start = w, a1 = accelerations(t, nullptr);
    for (int i = 0; i < 4; ++i) w[i] = w_start[i] + 0.5 * h * a1[i];
    const std::array<double, 4> a2 = accelerations(t + 0.5 * h, nullptr);
    for (int i = 0; i < 4; ++i) w[i] = w_start[i] + h * a2[i];
    for (int k = 0; k < 3; ++k) {
      if (locked[k] || normal(k, t + h) <= 0) continue;
      const double slip = w[k + 1] - w[k];
      if (slip_before[k] == 0 || slip_before[k] * slip > 0) continue;
      const std::array<double, 4> sliding = w;
      locked[k] = true;
      const auto [first, last] = body_of(k);
      double momentum = 0;
      for (int i = first; i <= last; ++i) momentum += w[i];
      for (int i = first; i <= last; ++i) w[i] = momentum / (last - first + 1);
      accelerations(t + h, &carried);
      if (too_much(k, t + h, carried)) {
        locked[k] = false;
        w = sliding;
      } else {
        ref.lock_times[k].push_back(t + slip_before[k] / (slip_before[k] - slip) * h);
      }
    }
  }
  return ref;
}

TEST(MslCoupledClutches, SwitchesWhenTheInputsSayAndKeepsTheAngularMomentumBalance) {
  EventRun run = simulate_path("examples/mechanics/msl_CoupledClutches.yaml");
  const e2e::CsvTable& t = run.table;
  // The inputs: clutch2 engages at T2 = 0.4 s, clutch3 at T3 = 0.9 s, both
  // leaving Free (2) at the step itself; clutch1 is engaged by
  // cos(2*pi*0.2*t) from the start and released (Free) where it reaches 0,
  // at 1.25 s.
  std::vector<Switch> mode2 = switches(t, "clutch2.mode");
  ASSERT_FALSE(mode2.empty());
  EXPECT_EQ(mode2.front().time, 0.4);
  EXPECT_EQ(mode2.front().from, 2.0);
  std::vector<Switch> mode3 = switches(t, "clutch3.mode");
  ASSERT_FALSE(mode3.empty());
  EXPECT_EQ(mode3.front().time, 0.9);
  EXPECT_EQ(mode3.front().from, 2.0);
  double released = std::nan("");
  for (const Switch& s : switches(t, "clutch1.mode"))
    if (s.to == 2.0 && std::isnan(released)) released = s.time;
  EXPECT_NEAR(released, 1.25, 1e-9);

  const std::array<std::string, 4> w{"J1.w", "J2.w", "J3.w", "J4.w"};
  const std::array<std::string, 3> clutch{"clutch1", "clutch2", "clutch3"};
  double largest_momentum_error = 0, largest_locked_slip = 0, largest_sliding_error = 0;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    double momentum = 0;
    for (const std::string& name : w) momentum += t.value(r, name);
    // The clutches are internal; the drive's torque integrates to (1 - cos(10*pi*t))/pi.
    largest_momentum_error =
        std::max(largest_momentum_error,
                 std::fabs(momentum - (10.0 + (1.0 - std::cos(10 * kPi * time)) / kPi)));
    // The inputs (at an event instant, the row before it has their left limits).
    const std::array<double, 3> fn{t.value(r, "clutch1.f_normalized"),
                                   t.value(r, "clutch2.f_normalized"),
                                   t.value(r, "clutch3.f_normalized")};
    ASSERT_NEAR(fn[0], std::cos(2 * kPi * 0.2 * time), 1e-12) << "t = " << time;
    if (time != 0.4) {
      ASSERT_EQ(fn[1], time > 0.4 ? 1.0 : 0.0) << "t = " << time;
    }
    if (time != 0.9) {
      ASSERT_EQ(fn[2], time > 0.9 ? 1.0 : 0.0) << "t = " << time;
    }
    for (int k = 0; k < 3; ++k) {
      const double mode = t.value(r, clutch[k] + ".mode"), tau = t.value(r, clutch[k] + ".tau");
      if (t.value(r, clutch[k] + ".locked") == 1.0) {
        largest_locked_slip =
            std::max(largest_locked_slip, std::fabs(t.value(r, w[k + 1]) - t.value(r, w[k])));
        ASSERT_LE(std::fabs(tau), 1.1 * 10.0 * fn[k] + 1e-9) << clutch[k] << " at t = " << time;
      } else if (mode == 1.0 || mode == -1.0) {  // sliding: 10*fn against the slip
        largest_sliding_error =
            std::max(largest_sliding_error, std::fabs(tau - mode * 10.0 * fn[k]));
      } else if (mode == 2.0) {
        ASSERT_LE(fn[k], 1e-9) << clutch[k] << " free at t = " << time;
        ASSERT_LT(std::fabs(tau), 1e-12) << clutch[k] << " at t = " << time;
      }
    }
  }
  EXPECT_LT(largest_momentum_error, 1e-6);
  EXPECT_LT(largest_locked_slip, 1e-9);
  EXPECT_LT(largest_sliding_error, 1e-9);
  // At 1.5 s: 10 + (1 - cos(15*pi))/pi = 10 + 2/pi; J2..J4 coast together.
  const size_t end = t.row_count() - 1;
  double final_momentum = 0;
  for (const std::string& name : w) final_momentum += t.value(end, name);
  EXPECT_NEAR(final_momentum, 10.0 + 2.0 / kPi, 1e-6);
  EXPECT_NEAR(t.value(end, "J2.w"), 2.4632, 1e-4);
  EXPECT_NEAR(t.value(end, "J4.w"), t.value(end, "J2.w"), 1e-9);
  EXPECT_NEAR(t.value(end, "J1.w"), 3.2471, 1e-4);

  // Lock and release instants against the independent simulation.
  DriveTrainReference ref = coupled_clutches_reference(1.5, 1e-6);
  for (int k = 0; k < 3; ++k) {
    std::vector<double> locks, releases;
    for (const Switch& s : switches(t, clutch[k] + ".locked"))
      (s.to == 1.0 ? locks : releases).push_back(s.time);
    ASSERT_EQ(locks.size(), ref.lock_times[k].size()) << clutch[k];
    for (size_t i = 0; i < locks.size(); ++i)
      EXPECT_NEAR(locks[i], ref.lock_times[k][i], 1e-5) << clutch[k] << " lock " << i;
    ASSERT_EQ(releases.size(), ref.release_times[k].size()) << clutch[k];
    for (size_t i = 0; i < releases.size(); ++i)
      EXPECT_NEAR(releases[i], ref.release_times[k][i], 1e-5) << clutch[k] << " release " << i;
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(t.value(t.row_count() - 1, w[i]), ref.w[i], 1e-4) << w[i];
  // Against MSL's reference result (modelica/MAP-LIB_ReferenceResults,
  // Modelica/Mechanics/Rotational/Examples/CoupledClutches/CoupledClutches.csv).
  // That result itself misses the momentum balance by 3.8e-5 N.m.s at 1.5 s
  // (sum of speeds 10.636657 for 10 + 2/pi = 10.636620).
  struct Reference {
    double time, J1_phi, J1_w, clutch1_w_rel, clutch2_phi_rel, clutch3_phi_rel;
  };
  for (const Reference& m : {Reference{0.75, 5.13846347332481, 3.88031719781074, -0.661340947469197,
                                       -1.39667286826109, -0.606853680471172},
                             Reference{1.5, 7.48609218389668, 3.24703456524066, -0.783826964342972,
                                       -1.39667286826109, -1.53672566460141}}) {
    EXPECT_NEAR(t.value_at(m.time, "J1.phi"), m.J1_phi, 1e-4) << "t = " << m.time;
    EXPECT_NEAR(t.value_at(m.time, "J1.w"), m.J1_w, 1e-4) << "t = " << m.time;
    EXPECT_NEAR(t.value_at(m.time, "clutch1.w_rel"), m.clutch1_w_rel, 1e-4) << "t = " << m.time;
    EXPECT_NEAR(t.value_at(m.time, "clutch2.phi_rel"), m.clutch2_phi_rel, 1e-6) << "t = " << m.time;
    EXPECT_NEAR(t.value_at(m.time, "clutch3.phi_rel"), m.clutch3_phi_rel, 1e-4) << "t = " << m.time;
  }
  // About 55 events: a dozen switches of the clutches, the input steps, and
  // crossings of relations in the branches not taken (sa against tau0_max
  // while sliding); chattering would be thousands.
  EXPECT_LT(run.events, 100);
}

// --- Modelica.Mechanics.Translational.Examples.Friction ---

TEST(MslTranslationalFriction, MassOnSupportFrictionFollowsTheStribeckStopAndStop2StaysInside) {
  EventRun run = simulate_path("examples/mechanics/msl_Friction.yaml");
  const e2e::CsvTable& t = run.table;
  // Breakaway where the sine force 25*sin(pi/2*t) reaches the static friction.
  EXPECT_NEAR(switch_time(t, "stop1.mode", 0.0, 1.0), std::asin(1.001 * 15.0 / 25.0) * 2 / kPi,
              1e-8);
  EXPECT_NEAR(switch_time(t, "supportFriction.mode", 0.0, 1.0), std::asin(15.0 / 25.0) * 2 / kPi,
              1e-8);
  double largest_dv = 0, largest_curve = 0;
  for (size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), v = t.value(r, "stop1.v");
    largest_dv = std::max(largest_dv, std::fabs(t.value(r, "mass.v") - v));
    const double mode = t.value(r, "stop1.mode");
    if (mode == 1.0 || mode == -1.0)  // sliding on the Stribeck curve
      largest_curve = std::max(
          largest_curve, std::fabs(t.value(r, "stop1.f") -
                                   (v + mode * (5.0 + 10.0 * std::exp(-2.0 * std::fabs(v))))));
    const double s2 = t.value(r, "stop2.s");
    ASSERT_GE(s2, -0.4 - 1e-12) << "t = " << time;
    ASSERT_LE(s2, 0.4 + 1e-12) << "t = " << time;
  }
  // Output rows between solver steps are interpolated: f = f(v) holds to about 1e-6 N there.
  EXPECT_LT(largest_curve, 1e-5);
  EXPECT_LT(largest_dv, 0.05);
  // stop2 hits the left stop first (v0 = -5 m/s) and is stopped dead.
  size_t impact = 0;
  EXPECT_GT(switch_time(t, "stop2.stopped", 0.0, -1.0, &impact), 0.0);
  ASSERT_GT(impact, 0u);
  EXPECT_EQ(t.value(impact, "stop2.v"), 0.0);
  EXPECT_NEAR(t.value(impact, "stop2.s"), -0.4, 1e-15);
  // MSL's reference result (modelica/MAP-LIB_ReferenceResults,
  // Modelica/Mechanics/Translational/Examples/Friction/Friction.csv): the
  // impact at 0.0605969540580153 s and the state at 5 s.
  EXPECT_NEAR(t.time(impact), 0.0605969540580153, 1e-6);
  const size_t last = t.row_count() - 1;
  EXPECT_NEAR(t.value(last, "stop1.s"), 1.76846282132044, 2e-4);
  EXPECT_NEAR(t.value(last, "stop1.v"), 6.86485858981257, 2e-4);
  EXPECT_NEAR(t.value(last, "mass.s"), 1.74723672793135, 2e-4);
  EXPECT_NEAR(t.value(last, "mass.v"), 6.84272940635481, 2e-4);
  EXPECT_NEAR(t.value(last, "stop2.s"), -0.247515847991475, 1e-5);
  // It ends stuck on the spring, whose force is below the static friction.
  const size_t end = t.row_count() - 1;
  EXPECT_EQ(t.value(end, "stop2.mode"), 0.0);
  EXPECT_LT(std::fabs(t.value(end, "spring.f")), 1.001 * (3.0 + 5.0));
  EXPECT_LT(std::fabs(t.value(end, "stop2.v")), 1e-12);
}

// --- Declarations: MSL's defaults and the conditional connectors ---

constexpr const char* kNewFrictionElements[] = {
    "Mechanics.Rotational.Components.Clutch", "Mechanics.Rotational.Components.OneWayClutch",
    "Mechanics.Translational.Components.SupportFriction",
    "Mechanics.Translational.Components.Brake"};

std::function<void(model::Component&)> with_flag(const std::string& name) {
  return [name](model::Component& c) { c.find_parameter(name)->binding = symbolic::Expr(1.0); };
}

bool has_connector(ComponentHarness& h, const std::string& name) {
  model::Component* child = h.component().find_child(name);
  return child && child->is_connector();
}

void expect_balanced(ComponentHarness& h) {
  EXPECT_EQ(static_cast<int>(h.equations().size()) + h.when_equation_count(),
            h.unknown_count() - h.connector_flow_and_input_count());
}

double default_of(ComponentHarness& h, const std::string& name) {
  const symbolic::Expr& binding = h.parameter(name).binding;
  EXPECT_TRUE(binding.is_constant()) << name;
  return binding.is_constant() ? binding.value() : std::nan("");
}

TEST(ClutchDeclarations, HaveMslDefaults) {
  for (const char* type :
       {"Mechanics.Rotational.Components.Clutch", "Mechanics.Rotational.Components.OneWayClutch"}) {
    SCOPED_TRACE(type);
    ComponentHarness h(type);
    EXPECT_EQ(default_of(h, "peak"), 1.0);
    EXPECT_EQ(default_of(h, "cgeo"), 1.0);
    EXPECT_EQ(default_of(h, "fn_max"), 1.0);  // MSL: start = 1
    EXPECT_EQ(default_of(h, "w_small"), 1e10);
    EXPECT_EQ(default_of(h, "phi_nominal"), 1e-4);
    EXPECT_EQ(default_of(h, "smoothness"), 1.0);   // LinearSegments
    EXPECT_EQ(default_of(h, "stateSelect"), 4.0);  // prefer
    EXPECT_EQ(h.component().find_variable("phi_rel")->state_select, model::StateSelect::Prefer);
    const model::ArrayParameter* mu_pos = h.component().find_array("mu_pos");
    ASSERT_NE(mu_pos, nullptr);
    ASSERT_EQ(mu_pos->rows, 1u);
    EXPECT_TRUE(mu_pos->at(0, 0).is_constant(0.0));
    EXPECT_TRUE(mu_pos->at(0, 1).is_constant(0.5));
    EXPECT_TRUE(has_connector(h, "f_normalized"));
  }
  ComponentHarness support_friction("Mechanics.Translational.Components.SupportFriction");
  EXPECT_EQ(default_of(support_friction, "v_small"), 1e-3);
  EXPECT_EQ(default_of(support_friction, "peak"), 1.0);
  const model::ArrayParameter* f_pos = support_friction.component().find_array("f_pos");
  ASSERT_NE(f_pos, nullptr);
  EXPECT_TRUE(f_pos->at(0, 1).is_constant(1.0));
  ComponentHarness brake("Mechanics.Translational.Components.Brake");
  EXPECT_EQ(default_of(brake, "v_small"), 1e-3);
  EXPECT_TRUE(brake.component().find_array("mu_pos")->at(0, 1).is_constant(0.5));
}

TEST(ClutchDeclarations, HeatPortTakesTheLossPowerAndSupportsTheReaction) {
  for (const char* type : kNewFrictionElements) {
    SCOPED_TRACE(type);
    ComponentHarness off(type);
    expect_balanced(off);
    EXPECT_FALSE(has_connector(off, "heatPort"));
    ComponentHarness on(type, with_flag("useHeatPort"));
    ASSERT_TRUE(has_connector(on, "heatPort"));
    expect_balanced(on);
    ASSERT_EQ(on.equations().size(), off.equations().size() + 1);
    int naming = 0;
    for (const auto& e : on.equations()) {
      const std::string text = symbolic::to_modelica(e.residual());
      if (text.find("heatPort") == std::string::npos) continue;
      ++naming;
      EXPECT_TRUE(text.find("lossPower") != std::string::npos) << text;
    }
    EXPECT_EQ(naming, 1);
  }
  for (const char* type : {"Mechanics.Translational.Components.SupportFriction",
                           "Mechanics.Translational.Components.Brake"}) {
    SCOPED_TRACE(type);
    ComponentHarness off(type);
    EXPECT_FALSE(has_connector(off, "support"));
    ComponentHarness on(type, with_flag("useSupport"));
    ASSERT_TRUE(has_connector(on, "support"));
    expect_balanced(on);
    // s = flange_a.s - support.s at a housing moved by 0.5 m; flange_b at flange_a.
    const std::map<std::string, double> values{
        {"s", 1.5},   {"flange_a.s", 2.0}, {"flange_b.s", 2.0},  {"support.s", 0.5}, {"s_a", 1.5},
        {"s_b", 1.5}, {"flange_a.f", 3.0}, {"flange_b.f", -1.0}, {"support.f", -2.0}};
    int naming = 0;
    for (const auto& e : on.equations()) {
      const std::string text = symbolic::to_modelica(e.residual());
      if (text.find("support.") == std::string::npos) continue;
      ++naming;
      const double r = symbolic::evaluate(e.residual(), [&](symbolic::SymbolId id) {
        return values.at(symbolic::symbol_name(id));
      });
      EXPECT_EQ(r, 0.0) << text;
    }
    EXPECT_EQ(naming, 4);  // s, s_a, s_b and the reaction
  }
}

}  // namespace
}  // namespace causeway::components::testing
