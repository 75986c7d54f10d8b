// ElectricalMagnetic.PowerElectronics.Control.InterleavedPWM: its connectors
// sized by n (ComponentHarness), the timing of its legs from the event rows,
// and the three-leg interleaved buck of examples/switching against one leg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/components/component_harness.hpp"
#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

TEST(InterleavedPWM, DeclaresFireAndNotFirePerLegAndTheInputOnlyWhenAsked) {
  ComponentHarness h(
      "ElectricalMagnetic.PowerElectronics.Control.InterleavedPWM");  // n = 3, constant duty
  for (const char* name : {"fire[1]", "fire[3]", "notFire[1]", "notFire[3]"})
    EXPECT_NE(h.component().find_child(name), nullptr) << name;
  EXPECT_EQ(h.component().find_child("fire[4]"), nullptr);
  EXPECT_EQ(h.component().find_child("dutyCycle"), nullptr);
  EXPECT_EQ(h.when_equation_count(), 3);  // one carrier restart per leg

  ComponentHarness input("ElectricalMagnetic.PowerElectronics.Control.InterleavedPWM",
                         [](model::Component& c) {
                           c.find_parameter("n")->binding = symbolic::Expr(2.0);
                           c.find_parameter("useConstantDutyCycle")->binding = symbolic::Expr(0.0);
                         });
  EXPECT_NE(input.component().find_child("dutyCycle"), nullptr);
  EXPECT_EQ(input.component().find_child("fire[3]"), nullptr);
  // Leg 2 of 2 at 1 kHz: its carrier period started at T_start[2]; at 0.4 ms
  // into it the sawtooth is 0.4, above a duty cycle of 0.3: not fired.
  input.set("f", 1000.0);
  input.set("dutyCycle", 0.3);
  input.set("T_start[1]", 0.0);
  input.set("T_start[2]", 0.5e-3);
  input.set("sawtooth[1]", 0.9);
  input.set("sawtooth[2]", 0.4);
  input.set("fire[1]", 0.0);
  input.set("fire[2]", 0.0);
  input.set("notFire[1]", 1.0);
  input.set("notFire[2]", 1.0);
  EXPECT_NEAR(input.max_residual(0.9e-3), 0.0, 1e-12);
  input.set("fire[2]", 1.0);
  EXPECT_EQ(input.max_residual(0.9e-3), 1.0);
}

struct Edges {
  std::vector<double> rising, falling;
};

// The instants where `name` changes, from the row pairs --event-rows writes.
Edges edges_of(const e2e::CsvTable& t, const std::string& name) {
  Edges edges;
  for (std::size_t r = 1; r < t.row_count(); ++r) {
    const double before = t.value(r - 1, name), after = t.value(r, name);
    if (before == after) continue;
    EXPECT_EQ(t.time(r), t.time(r - 1)) << name << " changes between grid rows at " << t.time(r);
    (after > before ? edges.rising : edges.falling).push_back(t.time(r));
  }
  return edges;
}

TEST(InterleavedPWM, EachLegFiresForTheDutyCycleAndTheLegsAreAThirdOfAPeriodApart) {
  const SwitchingRun run = simulate_switching(
      "tests/components/switching/netlists/interleaved_pwm.yaml", /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  const double T = 1e-3, D = 0.3;
  for (const char* modulator : {"pwm", "input"}) {
    const double start = std::string(modulator) == "pwm" ? 0.0 : 0.25e-3;
    std::vector<double> all_rising;
    for (int k = 1; k <= 3; ++k) {
      const std::string fire = std::string(modulator) + ".fire[" + std::to_string(k) + "]";
      const Edges e = edges_of(t, fire);
      std::vector<double> rising;
      for (double r : e.rising)
        if (r > start + 1e-12) rising.push_back(r);
      ASSERT_GE(rising.size(), 4u) << fire;
      for (std::size_t m = 0; m < rising.size(); ++m) {
        // Rises at the leg's carrier restarts: start + (k - 1)/3*T + whole periods.
        const double periods = (rising[m] - start - (k - 1) * T / 3) / T;
        EXPECT_NEAR(periods, std::round(periods), 1e-9) << fire << " rises at " << rising[m];
        // Falls D*T later: the leg is fired 30 % of the period.
        auto fall = std::upper_bound(e.falling.begin(), e.falling.end(), rising[m]);
        if (fall == e.falling.end()) continue;
        EXPECT_NEAR(*fall - rising[m], D * T, 1e-9) << fire << " from " << rising[m];
        all_rising.push_back(rising[m]);
      }
      // notFire is fire's complement on every row.
      if (std::string(modulator) == "pwm")
        for (std::size_t r = 0; r < t.row_count(); ++r)
          ASSERT_EQ(t.value(r, "pwm.notFire[" + std::to_string(k) + "]"), 1.0 - t.value(r, fire))
              << t.time(r);
    }
    // All legs' rising edges, in order, follow each other at T/3.
    std::sort(all_rising.begin(), all_rising.end());
    ASSERT_GE(all_rising.size(), 12u) << modulator;
    for (std::size_t m = 1; m < all_rising.size(); ++m)
      EXPECT_NEAR(all_rising[m] - all_rising[m - 1], T / 3, 1e-9)
          << modulator << " at " << all_rising[m];
  }
  // The constant-duty modulator fires leg 1 from t = 0 (its first carrier starts there).
  EXPECT_EQ(t.value(0, "pwm.fire[1]"), 1.0);
  EXPECT_EQ(t.value(0, "pwm.fire[2]"), 0.0);
}

struct Ripple {
  double average, peak_to_peak;
};

// The average of `name` over [from, to] (trapezoids) and its peak-to-peak
// swing averaged over the whole periods there.
Ripple ripple_of(const e2e::CsvTable& t, const std::string& name, double from, double to,
                 double period) {
  double swing = 0.0;
  int periods = 0;
  for (double start = from; start < to - 0.5 * period; start += period, ++periods) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t r = t.row_at(start); r < t.row_count() && t.time(r) <= start + period; ++r) {
      lo = std::min(lo, t.value(r, name));
      hi = std::max(hi, t.value(r, name));
    }
    swing += hi - lo;
  }
  return {t.average(name, from, to), swing / periods};
}

TEST(InterleavedBuck, AveragesDutyTimesInputWithASmallerRippleThanOneLeg) {
  const double Vin = 100, D = 0.3, f = 1e4, L = 1e-3, C = 20e-6, R = 5, period = 1 / f;
  const double from = 3e-3, to = 6e-3;  // 30 periods after the transient
  const SwitchingRun three = simulate_switching("examples/switching/interleaved_buck.yaml");
  const SwitchingRun one =
      simulate_switching("tests/components/switching/netlists/single_leg_buck.yaml");

  const Ripple output = ripple_of(three.table, "C.v", from, to, period);
  EXPECT_NEAR(output.average / (D * Vin), 1.0, 0.01) << output.average;
  const double leg_ripple = (Vin - D * Vin) * D / (f * L);  // 2.1 A
  for (int k = 1; k <= 3; ++k) {
    const Ripple leg = ripple_of(three.table, "L[" + std::to_string(k) + "].i", from, to, period);
    EXPECT_NEAR(leg.average, D * Vin / R / 3, 0.02) << "leg " << k;  // 2 A each
    EXPECT_NEAR(leg.peak_to_peak / leg_ripple, 1.0, 0.05)
        << "leg " << k << ": " << leg.peak_to_peak;
  }
  // The legs' sum ripples at 3*f by (Vin - 3*Vout)/L*D/f; C.v by that over 8*(3*f)*C.
  const double interleaved_estimate =
      (Vin - 3 * D * Vin) / L * D / f / (8 * 3 * f * C);  // 0.0625 V
  EXPECT_NEAR(output.peak_to_peak / interleaved_estimate, 1.0, 0.05) << output.peak_to_peak;

  const Ripple single = ripple_of(one.table, "C.v", from, to, period);
  EXPECT_NEAR(single.average / (D * Vin), 1.0, 0.01) << single.average;
  const double single_estimate = leg_ripple / (8 * f * C);  // 1.31 V
  EXPECT_NEAR(single.peak_to_peak / single_estimate, 1.0, 0.05) << single.peak_to_peak;
  EXPECT_LT(output.peak_to_peak, single.peak_to_peak / 10);
  std::printf(
      "interleaved buck: C.v %.5f V, ripple %.4f V (estimate %.4f V); one leg: %.5f V, ripple %.4f "
      "V "
      "(estimate %.4f V); %ld and %ld events\n",
      output.average, output.peak_to_peak, interleaved_estimate, single.average,
      single.peak_to_peak, single_estimate, three.events, one.events);
}

}  // namespace
}  // namespace causeway::components::testing
