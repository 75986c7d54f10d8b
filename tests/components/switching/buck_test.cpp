// examples/switching/buck_converter.yaml: average output D*Vin and the
// inductor ripple (Vin - Vout)*D/(f*L), over whole periods after start-up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kVin = 100.0, kD = 0.4, kF = 1e4, kL = 1e-3, kPeriod = 1.0 / kF;

TEST(BuckConverter, AverageOutputIsDutyTimesInputAndRippleMatchesTheEstimate) {
  const SwitchingRun run = simulate_switching("examples/switching/buck_converter.yaml");
  const e2e::CsvTable& t = run.table;
  const double from = 3e-3, to = 6e-3;  // 30 whole periods after the transient
  const double average = t.average("C.v", from, to);
  EXPECT_NEAR(average / (kD * kVin), 1.0, 0.01) << average;

  // Peak-to-peak inductor current, averaged over the periods.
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
  const double estimate = (kVin - average) * kD / (kF * kL);
  EXPECT_NEAR(ripple / estimate, 1.0, 0.10) << ripple << " vs " << estimate;
  std::printf("buck: average %.4f V (D*Vin = %.1f V), ripple %.4f A (estimate %.4f A), "
              "%ld events in 6 ms\n", average, kD * kVin, ripple, estimate, run.events);
}

}  // namespace
}  // namespace causeway::components::testing
