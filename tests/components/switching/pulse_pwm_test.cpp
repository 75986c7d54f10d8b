// Time events of PulseVoltage (sample() edges hit exactly) and the PWM-fired
// thyristors: latching versus gate turn-off, against the sine by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

TEST(PulseVoltage, EdgesAreTimeEventsAtTheExactInstants) {
  const SwitchingRun run = simulate_switching(
      "tests/components/switching/netlists/pulse_resistor.yaml", /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  const std::vector<double> edges = {0.5e-3, 0.8e-3, 1.5e-3, 1.8e-3, 2.5e-3, 2.8e-3};
  for (std::size_t k = 0; k < edges.size(); ++k) {
    std::vector<std::size_t> at;
    for (std::size_t r = 0; r < t.row_count(); ++r)
      if (std::abs(t.time(r) - edges[k]) < 1e-12) at.push_back(r);
    ASSERT_GE(at.size(), 2u) << "no event rows at " << edges[k];
    const bool rising = k % 2 == 0;
    EXPECT_DOUBLE_EQ(t.value(at.front(), "source.v"), rising ? 1.0 : 6.0) << edges[k];
    EXPECT_DOUBLE_EQ(t.value(at.back(), "source.v"), rising ? 6.0 : 1.0) << edges[k];
  }
  EXPECT_DOUBLE_EQ(t.value_at(0.6e-3, "source.v"), 6.0);
  EXPECT_NEAR(t.value_at(0.6e-3, "R.i"), 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(t.value_at(1.2e-3, "source.v"), 1.0);
  EXPECT_DOUBLE_EQ(t.value_at(3.6e-3, "source.v"), 1.0);  // nperiod = 3: no fourth pulse
  EXPECT_DOUBLE_EQ(t.value_at(4.6e-3, "source.v"), 1.0);
}

double sine_over_r(double time) { return std::sin(2.0 * std::numbers::pi * 50.0 * time); }

TEST(IdealThyristor, LatchesUntilTheCurrentReversesWhileTheGTOFollowsTheGate) {
  const SwitchingRun run = simulate_switching("tests/components/switching/netlists/thyristor_pwm.yaml");
  const e2e::CsvTable& t = run.table;
  struct Expect {
    double time;
    bool thyristor_on, gto_on;
  };
  const Expect expected[] = {
      {1.0e-3, true, true},    // fired before the carrier starts
      {4.0e-3, true, true},    // fired 2.5..4.5 ms
      {7.0e-3, true, false},   // latched; gate off
      {12.0e-3, false, false}, // current reversed at 10 ms
      {21.0e-3, false, false}, // positive voltage, not yet fired
      {23.5e-3, true, true},   // fired at 22.5 ms
      {26.0e-3, true, false},
      {29.0e-3, true, false},
      {31.0e-3, false, false},
      {41.0e-3, false, false},
      {43.0e-3, true, true},
  };
  for (const Expect& e : expected) {
    const std::size_t row = t.row_at(e.time);  // the output grid avoids the event instants
    const double on_current = sine_over_r(t.time(row)) * 10.0 / (10.0 + 1e-5);
    EXPECT_NEAR(t.value(row, "R1.i"), e.thyristor_on ? on_current : 0.0, 2e-4) << e.time;
    EXPECT_NEAR(t.value(row, "R2.i"), e.gto_on ? on_current : 0.0, 2e-4) << e.time;
  }
}

}  // namespace
}  // namespace causeway::components::testing
