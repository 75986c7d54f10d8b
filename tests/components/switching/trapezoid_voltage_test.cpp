// TrapezoidVoltage: the RC low-pass of examples/electrical/trapezoid_rc.yaml
// against the exact response to each linear piece of the source, with the
// corners as time events.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/components/switching/switching_simulation.hpp"

namespace causeway::components::testing {
namespace {

// One linear piece of the source from `start` on: v_s = a + b*(t - start).
struct Piece {
  double start, a, b;
};

// V = 10 V, rising 2 ms, width 3 ms, falling 2 ms, period 10 ms, nperiod 2, startTime 0.1 ms.
std::vector<Piece> source_pieces() {
  std::vector<Piece> pieces{{0.0, 0.0, 0.0}};
  for (int k = 0; k < 2; ++k) {
    const double t0 = 0.1e-3 + k * 10e-3;
    pieces.push_back({t0, 0.0, 10 / 2e-3});
    pieces.push_back({t0 + 2e-3, 10.0, 0.0});
    pieces.push_back({t0 + 5e-3, 10.0, -10 / 2e-3});
    pieces.push_back({t0 + 7e-3, 0.0, 0.0});
  }
  return pieces;
}

// tau*dv/dt = v_s - v solved piece by piece from v(0) = 0:
// v = a + b*(s - tau) + (v_start - a + b*tau)*exp(-s/tau), s = t - start.
double capacitor_by_hand(double t, double tau) {
  const std::vector<Piece> pieces = source_pieces();
  double v = 0.0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const double end = k + 1 < pieces.size() ? pieces[k + 1].start : INFINITY;
    const double s = std::min(t, end) - p.start;
    v = p.a + p.b * (s - tau) + (v - p.a + p.b * tau) * std::exp(-s / tau);
    if (t <= end) break;
  }
  return v;
}

double source_by_hand(double t) {
  const std::vector<Piece> pieces = source_pieces();
  const Piece* piece = &pieces.front();
  for (const Piece& p : pieces)
    if (t >= p.start) piece = &p;
  return piece->a + piece->b * (t - piece->start);
}

TEST(TrapezoidVoltage, ChargesAnRcLowPassAsTheExactPiecewiseSolution) {
  const SwitchingRun run = simulate_switching("examples/electrical/trapezoid_rc.yaml");
  const e2e::CsvTable& t = run.table;
  ASSERT_EQ(t.row_count(), 121u);
  const double tau = 1e3 * 1e-6;
  double worst_source = 0, worst_capacitor = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    worst_source =
        std::max(worst_source, std::abs(t.value(r, "source.v") - source_by_hand(t.time(r))));
    worst_capacitor =
        std::max(worst_capacitor, std::abs(t.value(r, "C.v") - capacitor_by_hand(t.time(r), tau)));
  }
  EXPECT_LT(worst_source, 1e-9);
  EXPECT_LT(worst_capacitor, 1e-5);
  EXPECT_NEAR(t.value_at(2e-3, "source.v"), 9.5, 1e-9);  // rising at 5 V/ms
  EXPECT_NEAR(t.value_at(6e-3, "source.v"), 5.5, 1e-9);  // falling from 10 V at 5.1 ms
  EXPECT_EQ(t.value_at(22e-3, "source.v"), 0.0);         // nperiod = 2: no third period
  EXPECT_NEAR(t.value_at(4e-3, "C.v"), 10 - 5 * (1 - std::exp(-2.0)) * std::exp(-1.9), 1e-5);
  // 4 corners per period, 3 periods begun by 30 ms (the clocks run on after
  // nperiod): all time events, none located by root finding.
  EXPECT_EQ(run.events, 12);
}

}  // namespace
}  // namespace causeway::components::testing
