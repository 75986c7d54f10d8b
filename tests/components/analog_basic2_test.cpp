// ElectricalMagnetic.Analog: the controlled sources (VCV, VCC, CCV, CCC), the
// Gyrator, the Transformer, the M_Transformer and the SaturatingInductor of Basic, the ideal op
// amps, Short and Idle of Ideal, each in a small circuit whose answer is worked out here by hand
// (Ohm's law, the coupled RL circuit's matrix exponential).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "tests/components/analog2_circuit.hpp"
#include "tests/components/component_harness.hpp"
#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {
namespace {

constexpr double pi = std::numbers::pi;

// The last row's value of `name`.
double final_value(const e2e::CsvTable& t, const std::string& name) {
  return t.value(t.row_count() - 1, name);
}

// A constant source E (5 V) through Rs (1 kOhm) into port 1 of `two_port`,
// whose port 2 feeds a load resistor from n2 to ground (p2 grounded), so the
// load current is load.i = i2 and load.v = Rl*i2.
AnalogRun controlled_source_circuit(const std::string& name, const std::string& two_port) {
  return run_circuit(name, R"(
model: ControlledSource
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: ConstantVoltage, V: 5}
  Rs: {type: Resistor, R: 1 kOhm}
  cs: )" + two_port + R"(
  load: {type: Resistor, R: 250}
  G: {type: Ground}
connections:
  - [E.p, Rs.p]
  - [Rs.n, cs.p1]
  - [cs.n1, E.n, G.p, cs.p2, load.n]
  - [cs.n2, load.p]
experiment: {startTime: 0, stopTime: 1, interval: 0.5}
outputs: [cs.v1, cs.i1, cs.v2, cs.i2, load.v, load.i, Rs.i]
)");
}

TEST(VCV, Port2VoltageIsGainTimesPort1VoltageWithNoInputCurrent) {
  const AnalogRun run = controlled_source_circuit("vcv", "{type: VCV, gain: 3}");
  const e2e::CsvTable& t = run.table;
  EXPECT_NEAR(final_value(t, "cs.i1"), 0.0, 1e-15);  // no input current: no drop over Rs
  EXPECT_NEAR(final_value(t, "cs.v1"), 5.0, 1e-12);
  EXPECT_NEAR(final_value(t, "cs.v2"), 15.0, 1e-12);
  // v2 = p2.v - n2.v = -load.v: load.v = -15 V, load.i = -15/250 = -60 mA = i2.
  EXPECT_NEAR(final_value(t, "load.v"), -15.0, 1e-12);
  EXPECT_NEAR(final_value(t, "cs.i2"), -0.06, 1e-14);
}

TEST(VCC, Port2CurrentIsTransconductanceTimesPort1Voltage) {
  const AnalogRun run = controlled_source_circuit("vcc", "{type: VCC, transConductance: 8 mS}");
  const e2e::CsvTable& t = run.table;
  EXPECT_NEAR(final_value(t, "cs.i1"), 0.0, 1e-15);
  EXPECT_NEAR(final_value(t, "cs.v1"), 5.0, 1e-12);
  EXPECT_NEAR(final_value(t, "cs.i2"), 0.04, 1e-14);  // 8 mS * 5 V
  EXPECT_NEAR(final_value(t, "load.i"), 0.04, 1e-14);
  EXPECT_NEAR(final_value(t, "load.v"), 10.0, 1e-11);  // 250 Ohm * 40 mA
}

TEST(CCV, Port2VoltageIsTransresistanceTimesPort1CurrentWithNoInputVoltage) {
  const AnalogRun run = controlled_source_circuit("ccv", "{type: CCV, transResistance: 200}");
  const e2e::CsvTable& t = run.table;
  EXPECT_NEAR(final_value(t, "cs.v1"), 0.0, 1e-15);  // a short: i1 = E/Rs = 5 mA
  EXPECT_NEAR(final_value(t, "cs.i1"), 5e-3, 1e-15);
  EXPECT_NEAR(final_value(t, "cs.v2"), 1.0, 1e-12);  // 200 Ohm * 5 mA
  EXPECT_NEAR(final_value(t, "load.v"), -1.0, 1e-12);
}

TEST(CCC, Port2CurrentIsGainTimesPort1Current) {
  const AnalogRun run = controlled_source_circuit("ccc", "{type: CCC, gain: 7}");
  const e2e::CsvTable& t = run.table;
  EXPECT_NEAR(final_value(t, "cs.v1"), 0.0, 1e-15);
  EXPECT_NEAR(final_value(t, "cs.i1"), 5e-3, 1e-15);
  EXPECT_NEAR(final_value(t, "cs.i2"), 35e-3, 1e-14);
  EXPECT_NEAR(final_value(t, "load.v"), 250.0 * 35e-3, 1e-11);  // 8.75 V
}

TEST(Gyrator, TurnsACapacitorIntoAnInductorOfCOverG1G2) {
  // A 1 V step through Rs = 10 Ohm into port 1, C = 1 mF at port 2:
  // L = C/(G1*G2) = 1e-3/(0.1*0.2) = 50 mH, tau = L/Rs = 5 ms,
  // i1 = (1/Rs)*(1 - exp(-t/tau)), v2 = i1/G2.
  const AnalogRun run = run_circuit("gyrator", R"(
model: GyratorInductor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: StepVoltage, V: 1}
  Rs: {type: Resistor, R: 10}
  gyrator: {type: Gyrator, G1: 0.1, G2: 0.2}
  C: {type: Capacitor, C: 1 mF}
  G: {type: Ground}
connections:
  - [E.p, Rs.p]
  - [Rs.n, gyrator.p1]
  - [gyrator.n1, E.n, G.p, gyrator.n2, C.n]
  - [gyrator.p2, C.p]
initial:
  - C.v = 0
experiment: {startTime: 0, stopTime: 20 ms, interval: 0.5 ms, tolerance: 1e-9}
outputs: [gyrator.i1, gyrator.v2, C.v]
)");
  const e2e::CsvTable& t = run.table;
  for (double time : {1e-3, 5e-3, 12e-3, 20e-3}) {
    const double i1 = 0.1 * (1 - std::exp(-time / 5e-3));
    EXPECT_NEAR(t.value_at(time, "gyrator.i1"), i1, 2e-7) << time;
    EXPECT_NEAR(t.value_at(time, "gyrator.v2"), i1 / 0.2, 1e-6) << time;
  }
  EXPECT_NEAR(t.value_at(5e-3, "gyrator.i1"), 0.0632121, 2e-7);  // 0.1*(1 - 1/e)
}

TEST(Transformer, OpenSecondaryVoltageIsMOverL1TimesThePrimary) {
  // A sine through R1 into the primary; the secondary open (n2 grounded), so
  // i2 = 0 and v2/v1 = M*der(i1)/(L1*der(i1)) = M/L1 = 1.6 at every instant.
  const AnalogRun run = run_circuit("transformer_open", R"(
model: TransformerOpen
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: SineVoltage, V: 10, f: 50}
  R1: {type: Resistor, R: 2}
  T: {type: Transformer, L1: 10 mH, L2: 40 mH, M: 16 mH}
  G: {type: Ground}
connections:
  - [E.p, R1.p]
  - [R1.n, T.p1]
  - [T.n1, E.n, G.p, T.n2]
initial:
  - T.i1 = 0
experiment: {startTime: 0, stopTime: 40 ms, interval: 0.1 ms, tolerance: 1e-9}
outputs: [T.v1, T.v2, T.i1, T.i2]
)");
  const e2e::CsvTable& t = run.table;
  int checked = 0;
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    EXPECT_EQ(t.value(row, "T.i2"), 0.0);
    const double v1 = t.value(row, "T.v1");
    EXPECT_NEAR(t.value(row, "T.v2"), 1.6 * v1, 1e-9 * (1 + std::abs(v1))) << t.time(row);
    if (std::abs(v1) > 0.5) ++checked;
  }
  EXPECT_GT(checked, 300);
  // The primary alone is an RL circuit, tau = L1/R1 = 5 ms: i1 by hand at 40 ms
  // (steady state plus the decayed transient).
  const double w = 2 * pi * 50, Z2 = 2.0 * 2.0 + w * 10e-3 * w * 10e-3,
               phi = std::atan2(w * 10e-3, 2.0);
  const double amplitude = 10.0 / std::sqrt(Z2);
  auto i1 = [&](double time) {
    return amplitude * (std::sin(w * time - phi) + std::sin(phi) * std::exp(-time / 5e-3));
  };
  EXPECT_NEAR(t.value_at(40e-3, "T.i1"), i1(40e-3), 1e-6);
  EXPECT_NEAR(t.value_at(7.3e-3, "T.i1"), i1(7.3e-3), 1e-6);
}

// The coupled RL circuit  L*der(i) = b - Rm*i  with L = [[L1, M], [M, L2]],
// Rm = diag(R1, R2), b = (V0, 0), i(0) = 0: i = i_ss + exp(A*t)*(0 - i_ss),
// A = -inv(L)*Rm, i_ss = (V0/R1, 0); exp(A*t) by Sylvester's formula for the
// two distinct real eigenvalues of A.
struct CoupledRL {
  double L1, L2, M, R1, R2, V0;
  std::pair<double, double> currents(double time) const {
    const double det = L1 * L2 - M * M;
    const double a11 = -L2 * R1 / det, a12 = M * R2 / det, a21 = M * R1 / det, a22 = -L1 * R2 / det;
    const double mean = (a11 + a22) / 2, root = std::sqrt(std::pow((a11 - a22) / 2, 2) + a12 * a21);
    const double l1 = mean + root, l2 = mean - root;
    const double e1 = std::exp(l1 * time), e2 = std::exp(l2 * time);
    // exp(A t) = (e1*(A - l2*I) - e2*(A - l1*I))/(l1 - l2)
    auto element = [&](double a, double diagonal) {
      return (e1 * (a - diagonal * l2) - e2 * (a - diagonal * l1)) / (l1 - l2);
    };
    const double iss = V0 / R1;
    // (i1, i2) = i_ss - exp(A t)*(iss, 0)
    return {iss - element(a11, 1.0) * iss, -element(a21, 0.0) * iss};
  }
};

TEST(Transformer, CoupledRLStepMatchesTheMatrixExponential) {
  // Primary: 1 V step through R1 = 1 Ohm; secondary loaded by R2 = 4 Ohm
  // (p2 to R2.p, R2.n to n2): v2 = -R2*i2.
  const AnalogRun run = run_circuit("transformer_coupled", coupled_rl_transformer("60 ms", "[T.v1, T.v2, T.i1, T.i2, T.dv]"));
  const e2e::CsvTable& t = run.table;
  const CoupledRL by_hand{10e-3, 40e-3, 16e-3, 1.0, 4.0, 1.0};
  // Eigenvalues -500/s and -55.6/s; the secondary current peaks near 5 ms.
  for (double time : {0.5e-3, 2e-3, 5e-3, 10e-3, 30e-3, 60e-3}) {
    const auto [i1, i2] = by_hand.currents(time);
    EXPECT_NEAR(t.value_at(time, "T.i1"), i1, 1e-6) << time;
    EXPECT_NEAR(t.value_at(time, "T.i2"), i2, 1e-6) << time;
    EXPECT_NEAR(t.value_at(time, "T.v2"), -4.0 * i2, 4e-6) << time;
    EXPECT_NEAR(t.value_at(time, "T.v1"), 1.0 - i1, 1e-6) << time;
  }
  const auto [i1_5ms, i2_5ms] = by_hand.currents(5e-3);
  EXPECT_NEAR(i1_5ms, 0.580225, 1e-6);  // also a 4th-order Runge-Kutta integration's
  EXPECT_NEAR(i2_5ms, -0.168845, 1e-6);
  EXPECT_NEAR(final_value(t, "T.i1"), 0.982163, 1e-6);  // toward V0/R1 = 1 A
}

TEST(M_Transformer, WithTwoInductorsIsTheTransformer) {
  // The coupled RL step above with L = {L1, M, L2}: the same matrix exponential.
  const AnalogRun run = run_circuit("m_transformer2", R"(
model: MTransformerCoupledRL
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: StepVoltage, V: 1}
  R1: {type: Resistor, R: 1}
  T: {type: M_Transformer, N: 2, L: [0.01, 0.016, 0.04]}
  R2: {type: Resistor, R: 4}
  G: {type: Ground}
connections:
  - [E.p, R1.p]
  - [R1.n, T.p[1]]
  - [T.n[1], E.n, G.p, T.n[2], R2.n]
  - [T.p[2], R2.p]
experiment: {startTime: 0, stopTime: 30 ms, interval: 0.25 ms, tolerance: 1e-10}
outputs: [T.i[1], T.i[2], T.v[2]]
)");
  const e2e::CsvTable& t = run.table;
  const CoupledRL by_hand{10e-3, 40e-3, 16e-3, 1.0, 4.0, 1.0};
  for (double time : {0.5e-3, 5e-3, 30e-3}) {
    const auto [i1, i2] = by_hand.currents(time);
    EXPECT_NEAR(t.value_at(time, "T.i[1]"), i1, 1e-6) << time;
    EXPECT_NEAR(t.value_at(time, "T.i[2]"), i2, 1e-6) << time;
    EXPECT_NEAR(t.value_at(time, "T.v[2]"), -4.0 * i2, 4e-6) << time;
  }
}

TEST(M_Transformer, ThreeCoupledWindingsMatchARungeKuttaIntegration) {
  // Lm = [[10, 16, 5], [16, 40, 8], [5, 8, 20]] mH; a 1 V step through 1 Ohm
  // into winding 1, windings 2 and 3 loaded by 4 Ohm and 2 Ohm:
  // Lm*der(i) = (1 - i1, -4*i2, -2*i3), integrated here with RK4 (h = 1 us).
  const AnalogRun run = run_circuit("m_transformer3", R"(
model: MTransformerThreeWindings
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: StepVoltage, V: 1}
  R1: {type: Resistor, R: 1}
  T: {type: M_Transformer, N: 3, L: [0.01, 0.016, 0.005, 0.04, 0.008, 0.02]}
  R2: {type: Resistor, R: 4}
  R3: {type: Resistor, R: 2}
  G: {type: Ground}
connections:
  - [E.p, R1.p]
  - [R1.n, T.p[1]]
  - [T.p[2], R2.p]
  - [T.p[3], R3.p]
  - [T.n[1], T.n[2], T.n[3], E.n, G.p, R2.n, R3.n]
experiment: {startTime: 0, stopTime: 20 ms, interval: 0.5 ms, tolerance: 1e-10}
outputs: [T.i[1], T.i[2], T.i[3]]
)");
  const double Lm[3][3] = {{10e-3, 16e-3, 5e-3}, {16e-3, 40e-3, 8e-3}, {5e-3, 8e-3, 20e-3}};
  // inv(Lm) by the adjugate.
  const double det = Lm[0][0] * (Lm[1][1] * Lm[2][2] - Lm[1][2] * Lm[2][1]) -
                     Lm[0][1] * (Lm[1][0] * Lm[2][2] - Lm[1][2] * Lm[2][0]) +
                     Lm[0][2] * (Lm[1][0] * Lm[2][1] - Lm[1][1] * Lm[2][0]);
  EXPECT_NEAR(det, 2520e-9, 1e-15);
  double inv[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      inv[r][c] = (Lm[r1][c1] * Lm[r2][c2] - Lm[r1][c2] * Lm[r2][c1]) / det;
    }
  using State = std::array<double, 3>;
  auto slope = [&](const State& i) {
    const State b = {1.0 - 1.0 * i[0], -4.0 * i[1], -2.0 * i[2]};
    State d{};
    for (int r = 0; r < 3; ++r) d[r] = inv[r][0] * b[0] + inv[r][1] * b[1] + inv[r][2] * b[2];
    return d;
  };
  auto plus = [](const State& a, double h, const State& d) {
    return State{a[0] + h * d[0], a[1] + h * d[1], a[2] + h * d[2]};
  };
  State i{0.0, 0.0, 0.0};
  const double h = 1e-6;
  int step = 0;
  for (double time : {1e-3, 4e-3, 10e-3, 20e-3}) {
    for (; step * h < time - h / 2; ++step) {
      const State k1 = slope(i), k2 = slope(plus(i, h / 2, k1)), k3 = slope(plus(i, h / 2, k2)),
                  k4 = slope(plus(i, h, k3));
      for (int r = 0; r < 3; ++r) i[r] += h / 6 * (k1[r] + 2 * k2[r] + 2 * k3[r] + k4[r]);
    }
    EXPECT_NEAR(run.table.value_at(time, "T.i[1]"), i[0], 1e-6) << time;
    EXPECT_NEAR(run.table.value_at(time, "T.i[2]"), i[1], 1e-6) << time;
    EXPECT_NEAR(run.table.value_at(time, "T.i[3]"), i[2], 1e-6) << time;
  }
  EXPECT_GT(std::abs(i[2]), 1e-3);  // the third winding does carry current
}

// MSL's Ipar of SaturatingInductor: x*(pi/2 - atan(x)) = (Lnom - Linf)/(Lzer - Linf), x =
// Ipar/Inom.
double saturating_Ipar(double Inom, double Lnom, double Lzer, double Linf) {
  const double ratio = (Lnom - Linf) / (Lzer - Linf);
  double low = 0, high = 100;
  for (int k = 0; k < 200; ++k) {
    const double x = (low + high) / 2;
    (x * (pi / 2 - std::atan(x)) < ratio ? low : high) = x;
  }
  return Inom * (low + high) / 2;
}

TEST(SaturatingInductor, HasItsNominalInductanceAtTheNominalCurrent) {
  ComponentHarness h("ElectricalMagnetic.Analog.Basic.SaturatingInductor");
  EXPECT_EQ(h.parameter("Lzer").unit, "H");
  // Defaults Inom = 1 A, Lnom = 1 H, Lzer = 2 H, Linf = 0.5 H: ratio 1/3.
  const double Ipar = saturating_Ipar(1, 1, 2, 0.5);
  EXPECT_NEAR(Ipar, 0.251725, 1e-6);  // 0.251725*(pi/2 - atan(0.251725)) = 1/3
  for (double i : {1.0, 0.3, -2.5}) {
    const double Lact = 0.5 + 1.5 * std::atan(i / Ipar) / (i / Ipar);
    const double Psi = 0.5 * i + 1.5 * Ipar * std::atan(i / Ipar);
    set_one_port(h, 0.7, i);
    h.set("Lact", Lact);
    h.set("Psi", Psi);
    h.set("der(Psi)", 0.7);
    EXPECT_NEAR(h.max_residual(), 0.0, 1e-12) << i;
    EXPECT_NEAR(Psi, Lact * i, 1e-12);            // Lact is the secant inductance Psi/i
    if (i == 1.0) EXPECT_NEAR(Lact, 1.0, 1e-12);  // = Lnom at Inom: what fixes Ipar
  }
  set_one_port(h, 0.0, 0.0);  // at i = 0, Lact = Lzer
  h.set("Lact", 2.0);
  h.set("Psi", 0.0);
  h.set("der(Psi)", 0.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
}

TEST(SaturatingInductor, FluxRisesLinearlyUnderAConstantVoltage) {
  // 2 V across the inductor (Inom = 2 A, Lnom = 0.1 H, Lzer = 0.3 H, Linf = 0.02 H)
  // from i = 0: Psi = 2*t, and i(t) is the root of Psi(i) = 2*t (by bisection here):
  // the current rises slowly while the core is unsaturated (Lzer), fast after.
  const AnalogRun run = run_circuit("saturating_inductor", R"(
model: SaturatingInductorOnAVoltage
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: ConstantVoltage, V: 2}
  L: {type: SaturatingInductor, Inom: 2, Lnom: 0.1, Lzer: 0.3, Linf: 0.02}
  G: {type: Ground}
connections:
  - [E.p, L.p]
  - [E.n, L.n, G.p]
initial:
  - L.i = 0
experiment: {startTime: 0, stopTime: 0.5, interval: 0.01, tolerance: 1e-10}
outputs: [L.i, L.Psi, L.Lact]
)");
  const double Ipar = saturating_Ipar(2, 0.1, 0.3, 0.02);
  auto flux = [&](double i) { return 0.02 * i + 0.28 * Ipar * std::atan(i / Ipar); };
  for (double time : {0.05, 0.1, 0.2, 0.5}) {
    double low = 0, high = 1e3;
    for (int k = 0; k < 200; ++k) {
      const double i = (low + high) / 2;
      (flux(i) < 2 * time ? low : high) = i;
    }
    const double i = (low + high) / 2;
    EXPECT_NEAR(run.table.value_at(time, "L.Psi"), 2 * time, 1e-7) << time;
    EXPECT_NEAR(run.table.value_at(time, "L.i"), i, 1e-6 * (1 + i)) << time;
    EXPECT_NEAR(run.table.value_at(time, "L.Lact"), 2 * time / i, 1e-6) << time;
  }
  // At Inom the inductance is Lnom: the flux there is Lnom*Inom = 0.2 Wb, reached at 0.1 s.
  EXPECT_NEAR(run.table.value_at(0.1, "L.i"), 2.0, 1e-5);
}

TEST(IdealOpAmp3Pin, InvertingAmplifierGainIsMinusR2OverR1) {
  // The example: ExpSineVoltage into R1 = 1 kOhm, R2 = 4.7 kOhm feedback,
  // a VCC stage after the op amp, and a saw tooth across a transformer.
  const NetlistRun run = run_netlist("examples/electrical/inverting_amplifier_expsine.yaml");
  const e2e::CsvTable& t = run.table;
  ASSERT_GT(t.row_count(), 100u);
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    const double time = t.time(row);
    const double v_in = std::exp(-10.0 * time) * std::sin(2 * pi * 50.0 * time);
    EXPECT_NEAR(t.value(row, "source.v"), v_in, 1e-12) << time;
    EXPECT_NEAR(t.value(row, "opAmp.out.v"), -4.7 * v_in, 1e-9) << time;
    EXPECT_NEAR(t.value(row, "opAmp.in_n.v"), 0.0, 1e-12) << time;  // virtual ground
    EXPECT_NEAR(t.value(row, "R1.i"), v_in / 1000.0, 1e-12) << time;
    EXPECT_NEAR(t.value(row, "load.v"), -9.4 * v_in, 1e-9) << time;  // 1 kOhm * 2 mS * out
    EXPECT_NEAR(t.value(row, "trafo.v2"), 1.6 * t.value(row, "trafo.v1"), 1e-9) << time;
  }
  // The saw tooth (3 V, 10 ms) across L1 = 10 mH: i1 = 1.5 A more after each
  // period, 1.5*k + 15000*T^2 at T into period k.
  EXPECT_NEAR(t.value_at(10e-3, "trafo.i1"), 1.5, 1e-6);
  EXPECT_NEAR(t.value_at(15e-3, "trafo.i1"), 1.875, 1e-6);
  EXPECT_NEAR(t.value_at(30e-3, "trafo.i1"), 4.5, 1e-6);
  EXPECT_NEAR(t.value_at(37e-3, "trafo.i1"), 4.5 + 15000 * 49e-6, 1e-6);
}

TEST(IdealOpAmp, NullatorInputAndNoratorOutputMakeTheInvertingAmplifier) {
  const AnalogRun run = run_circuit("ideal_opamp", R"(
model: InvertingAmplifierFourPin
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  source: {type: SineVoltage, V: 2, f: 100}
  R1: {type: Resistor, R: 2 kOhm}
  R2: {type: Resistor, R: 5 kOhm}
  opAmp: {type: IdealOpAmp}
  G: {type: Ground}
connections:
  - [source.p, R1.p]
  - [R1.n, R2.p, opAmp.n1]
  - [R2.n, opAmp.p2]
  - [source.n, opAmp.p1, opAmp.n2, G.p]
experiment: {startTime: 0, stopTime: 10 ms, interval: 0.1 ms}
outputs: [source.v, opAmp.v1, opAmp.i1, opAmp.v2, opAmp.i2]
)");
  const e2e::CsvTable& t = run.table;
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    const double v_in = t.value(row, "source.v");
    EXPECT_NEAR(t.value(row, "opAmp.v2"), -2.5 * v_in, 1e-10) << t.time(row);
    EXPECT_EQ(t.value(row, "opAmp.v1"), 0.0);
    EXPECT_EQ(t.value(row, "opAmp.i1"), 0.0);
    // The output takes the feedback current: R2.i = (0 - v2)/R2 = v_in/R1 enters p2.
    EXPECT_NEAR(t.value(row, "opAmp.i2"), v_in / 2000.0, 1e-12) << t.time(row);
  }
}

TEST(Short, HasNoVoltageAtAnyCurrent) {
  ComponentHarness h("ElectricalMagnetic.Analog.Ideal.Short");
  set_one_port(h, 3.0, 3.0, 12.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  set_one_port(h, 3.5, 3.0, 12.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.5);
}

TEST(Idle, HasNoCurrentAtAnyVoltage) {
  ComponentHarness h("ElectricalMagnetic.Analog.Ideal.Idle");
  set_one_port(h, 230.0, -5.0, 0.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  set_one_port(h, 230.0, -5.0, 1e-3);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1e-3);
}

}  // namespace
}  // namespace causeway::components::testing
