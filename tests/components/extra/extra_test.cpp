// IdealTransformer, TriggeredSampler and examples/switching/boost_converter.yaml
// end to end through the pipeline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

TEST(IdealTransformer, SecondaryVoltageIsPrimaryOverNAndPowerIsConserved) {
  const e2e::CsvTable t = simulate_switching("tests/components/extra/netlists/transformer.yaml").table;
  ASSERT_GT(t.row_count(), 100u);
  double peak = 0.0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double v1 = t.value(r, "T.v1"), v2 = t.value(r, "T.v2");
    const double i1 = t.value(r, "T.i1"), i2 = t.value(r, "T.i2");
    ASSERT_NEAR(v2, v1 / 2.0, 1e-9) << "t = " << t.time(r);
    ASSERT_NEAR(i2, -2.0 * i1, 1e-9) << "t = " << t.time(r);
    ASSERT_NEAR(v1 * i1, -v2 * i2, 1e-9) << "t = " << t.time(r);    // power in = power out
    ASSERT_NEAR(v1 * i1, t.value(r, "R.v") * t.value(r, "R.i"), 1e-9);  // into the load
    ASSERT_NEAR(v1, t.value(r, "V.v"), 1e-9);
    ASSERT_NEAR(v1, 10.0 * std::sin(2.0 * M_PI * 50.0 * t.time(r)), 1e-6);
    peak = std::max(peak, v1 * i1);
  }
  EXPECT_NEAR(peak, 5.0 * 5.0 / 5.0, 0.01);  // (10/2)^2 / 5 Ohm
}

// The trigger y = sample(...) is true only at its instants: pre(trigger) is
// false again at the next one, so every instant is an edge.
TEST(TriggeredSampler, HoldsTheInputOfTheLastRisingTrigger) {
  const e2e::CsvTable t =
      simulate_switching("tests/components/extra/netlists/triggered.yaml", true).table;
  int checked = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    const double k = std::floor((time - 0.05) / 0.25);
    if (std::fabs(time - (0.05 + 0.25 * std::round((time - 0.05) / 0.25))) < 1e-9) continue;
    const double expected = time < 0.05 ? 0.0 : 0.05 + 0.25 * k;
    ASSERT_NEAR(t.value(r, "ts.y"), expected, 1e-12) << "t = " << time;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

constexpr double kVin = 20.0, kD = 0.5, kF = 1e4, kL = 1e-3, kPeriod = 1.0 / kF;

TEST(BoostConverter, AverageOutputIsVinOverOneMinusDAndRippleMatchesTheEstimate) {
  const SwitchingRun run = simulate_switching("examples/switching/boost_converter.yaml");
  const e2e::CsvTable& t = run.table;
  const double from = 4e-3, to = 10e-3;  // 60 whole periods after the transient
  const double average = t.average("C.v", from, to);
  const double expected = kVin / (1.0 - kD);
  EXPECT_NEAR(average / expected, 1.0, 0.01) << average;

  double ripple_sum = 0.0;
  int periods = 0;
  for (double start = from; start < to - 0.5 * kPeriod; start += kPeriod, ++periods) {
    double lo = 1e9, hi = -1e9;
    for (std::size_t r = t.row_at(start); r < t.row_count() && t.time(r) <= start + kPeriod; ++r) {
      lo = std::min(lo, t.value(r, "L.i"));
      hi = std::max(hi, t.value(r, "L.i"));
    }
    ripple_sum += hi - lo;
  }
  const double ripple = ripple_sum / periods;
  const double estimate = kVin * kD / (kF * kL);
  EXPECT_NEAR(ripple / estimate, 1.0, 0.10) << ripple << " vs " << estimate;
  std::printf("boost: average %.4f V (Vin/(1-D) = %.1f V), ripple %.4f A (estimate %.4f A), "
              "%ld events in 10 ms\n", average, expected, ripple, estimate, run.events);
}

}  // namespace
}  // namespace causeway::components::testing
