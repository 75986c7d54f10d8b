// examples/switching/half_wave_rectifier.yaml against the hand calculation
// of its header: conduction from t_on to t_off of each period, the ripple.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kV = 10.0, kOmega = 2.0 * std::numbers::pi * 50.0, kRC = 100.0 * 1e-3, kT = 0.02;

struct HandCalculation {
  double t_off, v_max, t_on, v_min;  // t_on in the period after t_off
};

// t_off where the sine falls faster than the RC decay; t_on where the decay
// meets the sine again (bisection on the 2nd quarter of the next period).
HandCalculation hand_calculation() {
  HandCalculation h;
  h.t_off = (std::numbers::pi - std::atan(kOmega * kRC)) / kOmega;
  h.v_max = kV * std::sin(kOmega * h.t_off);
  auto gap = [&](double t) { return h.v_max * std::exp(-(t - h.t_off) / kRC) - kV * std::sin(kOmega * t); };
  double a = kT, b = kT + kT / 4.0;
  for (int k = 0; k < 100; ++k) {
    const double m = 0.5 * (a + b);
    (gap(a) * gap(m) <= 0.0 ? b : a) = m;
  }
  h.t_on = a;
  h.v_min = kV * std::sin(kOmega * h.t_on);
  return h;
}

TEST(HalfWaveRectifier, HandCalculationMatchesTheExampleHeader) {
  const HandCalculation h = hand_calculation();
  EXPECT_NEAR(h.t_off, 5.1013e-3, 1e-7);
  EXPECT_NEAR(h.t_on, 23.142e-3, 1e-6);
  EXPECT_NEAR(kV - h.v_min, 1.655, 1e-3);
}

TEST(HalfWaveRectifier, ConductsFromTOnToTOffEveryPeriodWithTheHandRipple) {
  const HandCalculation h = hand_calculation();
  const SwitchingRun run =
      simulate_switching("examples/switching/half_wave_rectifier.yaml", /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  // The diode's event instants: groups of rows at one time (before/after
  // rows). At turn-off s passes zero with v ~ 0 and the diode may switch back
  // and forth within nanoseconds: events closer than 1 us count as one.
  std::vector<double> turn_on, turn_off;
  double state = t.value(0, "D.off"), last_event = -1.0;
  for (std::size_t r = 0; r + 1 < t.row_count();) {
    std::size_t last = r;
    while (last + 1 < t.row_count() && t.time(last + 1) == t.time(r)) ++last;
    const double after = t.value(last, "D.off");
    if (last > r && after != state) {
      const bool same_cluster = t.time(r) - last_event < 1e-6;
      auto& list = after == 0.0 ? turn_on : turn_off;
      auto& other = after == 0.0 ? turn_off : turn_on;
      if (same_cluster) other.pop_back();  // the cluster nets out to no change
      else list.push_back(t.time(r));
      state = after;
      last_event = t.time(r);
    }
    r = last + 1;
  }
  turn_on.erase(turn_on.begin(), std::find_if(turn_on.begin(), turn_on.end(),
                                              [](double x) { return x > 1e-3; }));
  // From the first turn-off on, the regime is periodic (C starts at 1 V).
  ASSERT_GE(turn_off.size(), 4u);
  ASSERT_GE(turn_on.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(std::fmod(turn_off[k], kT), h.t_off, 5e-6) << k;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(std::fmod(turn_on[k], kT), h.t_on - kT, 5e-6) << k;

  double v_max = -1e9, v_min = 1e9;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    if (t.time(r) < 3 * kT || t.time(r) > 4 * kT) continue;
    v_max = std::max(v_max, t.value(r, "C.v"));
    v_min = std::min(v_min, t.value(r, "C.v"));
  }
  EXPECT_NEAR(v_max, kV, 0.005);  // C follows the source over its peak
  EXPECT_NEAR(v_min, h.v_min, 0.01);
  EXPECT_NEAR((v_max - v_min) / (kV - h.v_min), 1.0, 0.01);
  std::printf("rectifier: ripple %.4f V (hand %.4f V), events %ld in 0.1 s\n", v_max - v_min,
              kV - h.v_min, run.events);
}

}  // namespace
}  // namespace causeway::components::testing
