// ElectricalMagnetic.Analog.Sources, the waveforms added after the first set
// (ExpSine, Exponentials, Cosine, SawTooth, and the current forms of Ramp,
// Pulse, Trapezoid): each law at chosen instants against MSL's formula
// evaluated here by hand, and the event-driven ones simulated into a resistor,
// their edges checked as time events on the event rows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "tests/components/analog2_circuit.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

constexpr double pi = std::numbers::pi;

// A source's own law at time t: its OnePort set to the expected voltage (or
// current) leaves no residual, and one 0.25 off leaves exactly 0.25.
void expect_law_at(ComponentHarness& h, bool voltage, double t, double expected) {
  if (voltage)
    set_one_port(h, expected, 0.3);
  else
    set_one_port(h, -2.0, expected);
  EXPECT_NEAR(h.max_residual(t), 0.0, 1e-12) << "t = " << t;
  if (voltage)
    set_one_port(h, expected + 0.25, 0.3);
  else
    set_one_port(h, -2.0, expected + 0.25);
  EXPECT_NEAR(h.max_residual(t), 0.25, 1e-12) << "t = " << t;
}

TEST(ExpSineVoltage, IsADampedSineAfterStartTimeAndTheOffsetBefore) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.ExpSineVoltage");
  EXPECT_EQ(h.parameter("V").unit, "V");
  EXPECT_EQ(h.parameter("damping").unit, "1/s");
  EXPECT_EQ(h.parameter("f").unit, "Hz");
  const double V = 3.0, f = 10.0, phase = 0.4, damping = 20.0, offset = 0.5, start = 0.02;
  h.set("V", V);
  h.set("f", f);
  h.set("phase", phase);
  h.set("damping", damping);
  h.set("offset", offset);
  h.set("startTime", start);
  expect_law_at(h, true, 0.01, offset);  // before startTime
  for (double t : {0.02, 0.031, 0.07, 0.2}) {
    const double T = t - start;
    expect_law_at(h, true, t,
                  offset + V * std::exp(-damping * T) * std::sin(2 * pi * f * T + phase));
  }
  // At T = 1/(4f) = 25 ms: V*exp(-0.5)*sin(pi/2 + 0.4) = 3*0.606531*0.921061 = 1.675955 (+ offset).
  const double quarter = V * std::exp(-0.5) * std::cos(0.4);
  EXPECT_NEAR(quarter, 1.675955, 1e-6);
  expect_law_at(h, true, 0.045, offset + quarter);
}

TEST(ExpSineVoltage, DefaultsAreMslsOnes) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.ExpSineVoltage");
  // V = 1, f = 2 Hz, phase = 0, damping = 1/s, offset = 0, startTime = 0:
  // at t = 0.125 s (a quarter period) v = exp(-0.125) = 0.882497.
  expect_law_at(h, true, 0.125, std::exp(-0.125));
}

TEST(ExpSineCurrent, DrivesTheDampedSineAsItsCurrent) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.ExpSineCurrent");
  EXPECT_EQ(h.parameter("I").unit, "A");
  EXPECT_EQ(h.parameter("offset").unit, "A");
  h.set("I", 2.0);
  h.set("f", 5.0);
  h.set("damping", 4.0);
  h.set("startTime", 0.1);
  expect_law_at(h, false, 0.05, 0.0);
  for (double t : {0.13, 0.3})
    expect_law_at(h, false, t,
                  2.0 * std::exp(-4.0 * (t - 0.1)) * std::sin(2 * pi * 5.0 * (t - 0.1)));
}

TEST(ExponentialsVoltage, RisesTowardVMaxThenFallsFromTheValueAtRiseTime) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.ExponentialsVoltage");
  EXPECT_EQ(h.parameter("vMax").unit, "V");
  EXPECT_EQ(h.parameter("riseTimeConst").unit, "s");
  const double vMax = 10.0, riseTime = 0.3, tauRise = 0.1, offset = -1.0, start = 0.2;
  h.set("vMax", vMax);
  h.set("riseTime", riseTime);
  h.set("riseTimeConst", tauRise);  // fallTimeConst left to its binding = riseTimeConst
  h.set("offset", offset);
  h.set("startTime", start);
  expect_law_at(h, true, 0.1, offset);
  for (double t : {0.2, 0.25, 0.45})
    expect_law_at(h, true, t, offset + vMax * (1 - std::exp(-(t - start) / tauRise)));
  const double y_riseTime = vMax * (1 - std::exp(-riseTime / tauRise));  // 9.50213
  EXPECT_NEAR(y_riseTime, 9.502129, 1e-6);
  for (double t : {0.5, 0.6, 1.0})
    expect_law_at(h, true, t, offset + y_riseTime * std::exp(-(t - start - riseTime) / tauRise));
  h.set("fallTimeConst", 0.5);  // a fall time constant of its own
  expect_law_at(h, true, 1.0, offset + y_riseTime * std::exp(-(1.0 - 0.5) / 0.5));
}

TEST(ExponentialsCurrent, NamesItsBoundIMax) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.ExponentialsCurrent");
  EXPECT_EQ(h.parameter("iMax").unit, "A");
  // Defaults: iMax = 1, riseTime = 0.5, riseTimeConst = fallTimeConst = 0.1.
  expect_law_at(h, false, 0.2, 1 - std::exp(-2.0));
  expect_law_at(h, false, 0.7, (1 - std::exp(-5.0)) * std::exp(-2.0));
}

TEST(CosineVoltage, IsTheShiftedCosine) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.CosineVoltage");
  const double V = 230.0 * std::sqrt(2.0), f = 50.0, phase = -0.5, offset = 1.0, start = 0.004;
  h.set("V", V);
  h.set("f", f);
  h.set("phase", phase);
  h.set("offset", offset);
  h.set("startTime", start);
  expect_law_at(h, true, 0.002, offset);
  expect_law_at(h, true, start, offset + V * std::cos(phase));  // 287.05 V + offset
  for (double t : {0.0071, 0.019, 0.0333})
    expect_law_at(h, true, t, offset + V * std::cos(2 * pi * f * (t - start) + phase));
}

TEST(CosineCurrent, StartsAtItsAmplitudeWithZeroPhase) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.CosineCurrent");
  h.set("I", 4.0);
  h.set("f", 2.0);
  expect_law_at(h, false, 0.0, 4.0);
  expect_law_at(h, false, 0.125, 0.0);  // a quarter period
  expect_law_at(h, false, 0.25, -4.0);
}

TEST(RampCurrent, RisesLinearlyOverItsDuration) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sources.RampCurrent");
  EXPECT_EQ(h.parameter("duration").unit, "s");
  h.set("I", 6.0);
  h.set("duration", 3.0);
  h.set("offset", 1.0);
  h.set("startTime", 1.0);
  expect_law_at(h, false, 0.5, 1.0);
  expect_law_at(h, false, 2.0, 1.0 + 2.0);  // a third of the way: 6/3
  expect_law_at(h, false, 3.5, 1.0 + 5.0);
  expect_law_at(h, false, 4.0, 1.0 + 6.0);
  expect_law_at(h, false, 9.0, 1.0 + 6.0);
}

// The rows at an event instant: the first before the event, the last after it.
struct EventRows {
  double before, after;
};
EventRows rows_at(const e2e::CsvTable& t, double instant, const std::string& name) {
  std::vector<std::size_t> at;
  for (std::size_t r = 0; r < t.row_count(); ++r)
    if (std::abs(t.time(r) - instant) < 1e-12) at.push_back(r);
  EXPECT_GE(at.size(), 2u) << "no event rows at " << instant;
  if (at.size() < 2) return {NAN, NAN};
  return {t.value(at.front(), name), t.value(at.back(), name)};
}

bool at_any(double time, const std::vector<double>& instants) {
  for (double instant : instants)
    if (std::abs(time - instant) < 1e-12) return true;
  return false;
}

// MSL's saw tooth: offset + V*(t - T_start)/period with T_start the last
// startTime + k*period, 0 before startTime.
double saw_tooth(double t, double V, double period, double offset, double start) {
  if (t < start) return offset;
  const double k = std::floor((t - start) / period);
  return offset + V * (t - start - k * period) / period;
}

TEST(SawToothVoltage, RampsEachPeriodAndDropsAtTimeEvents) {
  const AnalogRun run = run_circuit("saw_tooth_voltage", R"(
model: SawToothIntoResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: SawToothVoltage, V: 4, period: 2 ms, offset: -1, startTime: 0.5 ms}
  R: {type: Resistor, R: 8}
  G: {type: Ground}
connections:
  - [source.p, R.p]
  - [source.n, R.n, G.p]
experiment: {startTime: 0, stopTime: 7 ms, interval: 0.11 ms, tolerance: 1e-8}
outputs: [source.v, R.i]
)",
                                    /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  const std::vector<double> drops = {2.5e-3, 4.5e-3, 6.5e-3};
  int checked = 0;
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    if (at_any(t.time(row), drops)) continue;  // two rows there: before and after
    const double expected = saw_tooth(t.time(row), 4.0, 2e-3, -1.0, 0.5e-3);
    EXPECT_NEAR(t.value(row, "source.v"), expected, 1e-9) << t.time(row);
    EXPECT_NEAR(t.value(row, "R.i"), expected / 8.0, 1e-9) << t.time(row);
    ++checked;
  }
  EXPECT_GE(checked, 64);  // the 0.11 ms grid to 7 ms
  // The drops at 2.5, 4.5, 6.5 ms: from offset + V = 3 V to the offset -1 V.
  for (double edge : drops) {
    const EventRows e = rows_at(t, edge, "source.v");
    EXPECT_NEAR(e.before, 3.0, 1e-9) << edge;
    EXPECT_NEAR(e.after, -1.0, 1e-9) << edge;
  }
}

TEST(SawToothCurrent, DrivesTheSawToothThroughTheLoad) {
  // The source's current flows from p through it to n, then through R to ground.
  const AnalogRun run = run_circuit("saw_tooth_current", R"(
model: SawToothCurrentIntoResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: SawToothCurrent, I: 0.5, period: 1 ms}
  R: {type: Resistor, R: 20}
  G: {type: Ground}
connections:
  - [source.n, R.p]
  - [source.p, R.n, G.p]
experiment: {startTime: 0, stopTime: 3.5 ms, interval: 0.07 ms, tolerance: 1e-8}
outputs: [source.i, R.v]
)",
                                    /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  const std::vector<double> drops = {1e-3, 2e-3, 3e-3};
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    if (at_any(t.time(row), drops)) continue;
    const double expected = saw_tooth(t.time(row), 0.5, 1e-3, 0.0, 0.0);
    EXPECT_NEAR(t.value(row, "source.i"), expected, 1e-9) << t.time(row);
    EXPECT_NEAR(t.value(row, "R.v"), 20.0 * expected, 1e-8) << t.time(row);
  }
  for (double edge : drops) {
    const EventRows e = rows_at(t, edge, "R.v");
    EXPECT_NEAR(e.before, 10.0, 1e-8) << edge;
    EXPECT_NEAR(e.after, 0.0, 1e-8) << edge;
  }
}

TEST(PulseCurrent, EdgesAreTimeEventsAndNperiodEndsThePulses) {
  const AnalogRun run = run_circuit("pulse_current", R"(
model: PulseCurrentIntoResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: PulseCurrent, I: 2, width: 25, period: 1 ms, nperiod: 2, offset: 0.5, startTime: 0.2 ms}
  R: {type: Resistor, R: 3}
  G: {type: Ground}
connections:
  - [source.n, R.p]
  - [source.p, R.n, G.p]
experiment: {startTime: 0, stopTime: 4 ms, interval: 0.07 ms, tolerance: 1e-8}
outputs: [source.i, R.v]
)",
                                    /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  // High from 0.2 to 0.45 ms and from 1.2 to 1.45 ms: 2.5 A, 7.5 V; else 0.5 A, 1.5 V.
  const std::vector<double> edges = {0.2e-3, 0.45e-3, 1.2e-3, 1.45e-3};
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const EventRows e = rows_at(t, edges[k], "source.i");
    const bool rising = k % 2 == 0;
    EXPECT_NEAR(e.before, rising ? 0.5 : 2.5, 1e-12) << edges[k];
    EXPECT_NEAR(e.after, rising ? 2.5 : 0.5, 1e-12) << edges[k];
  }
  EXPECT_NEAR(t.value_at(0.35e-3, "R.v"), 7.5, 1e-9);
  EXPECT_NEAR(t.value_at(0.84e-3, "R.v"), 1.5, 1e-9);
  EXPECT_NEAR(t.value_at(1.26e-3, "R.v"), 7.5, 1e-9);
  EXPECT_NEAR(t.value_at(2.24e-3, "R.v"), 1.5, 1e-9);  // nperiod = 2: no third pulse (2.2 ms)
  EXPECT_NEAR(t.value_at(3.22e-3, "R.v"), 1.5, 1e-9);
}

TEST(TrapezoidCurrent, RisesHoldsFallsAndRestsEachPeriod) {
  const AnalogRun run = run_circuit("trapezoid_current", R"(
model: TrapezoidCurrentIntoResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: TrapezoidCurrent, I: 4, rising: 1 ms, width: 2 ms, falling: 0.5 ms, period: 5 ms,
           offset: 1, startTime: 1 ms}
  R: {type: Resistor, R: 2}
  G: {type: Ground}
connections:
  - [source.n, R.p]
  - [source.p, R.n, G.p]
experiment: {startTime: 0, stopTime: 12 ms, interval: 0.1 ms, tolerance: 1e-8}
outputs: [source.i, R.v]
)",
                                    /*event_rows=*/true);
  const e2e::CsvTable& t = run.table;
  // Period from T0 = 1 + 5k ms: rising to 5 A over 1 ms, 5 A for 2 ms, falling
  // to 1 A over 0.5 ms, 1 A for 1.5 ms.
  struct Expect {
    double time, current;
  };
  const Expect expected[] = {{0.5e-3, 1.0}, {1.5e-3, 3.0}, {2.5e-3, 5.0},
                             {4.2e-3, 3.4}, {5.0e-3, 1.0}, {6.3e-3, 2.2},
                             {8.5e-3, 5.0}, {9.3e-3, 2.6}, {11.8e-3, 4.2}};
  for (const Expect& e : expected) {
    EXPECT_NEAR(t.value_at(e.time, "source.i"), e.current, 1e-9) << e.time;
    EXPECT_NEAR(t.value_at(e.time, "R.v"), 2.0 * e.current, 1e-8) << e.time;
  }
  // The corners are time events: 5 A on both sides of 2 ms (end of rising), the
  // falling phase ends at 4.5 ms in 1 A.
  EXPECT_NEAR(rows_at(t, 2e-3, "source.i").after, 5.0, 1e-12);
  EXPECT_NEAR(rows_at(t, 4.5e-3, "source.i").after, 1.0, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
