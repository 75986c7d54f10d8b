// ElectricalMagnetic.Analog.Semiconductors: ZDiode, NMOS and PMOS. Their
// characteristics are written out here again from MSL 4.0's ZDiode.mo,
// NMOS.mo and PMOS.mo and compared with the components' residuals in every
// working area; small circuits are solved here by bisection and compared
// with the simulated operating points (a Zener regulator, a MOS with a drain
// resistor).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "tests/components/analog2_circuit.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

double final_value(const e2e::CsvTable& t, const std::string& name) {
  return t.value(t.row_count() - 1, name);
}

// The root of a decreasing f on [low, high].
double bisect(const std::function<double(double)>& f, double low, double high) {
  for (int k = 0; k < 200; ++k) {
    const double mid = (low + high) / 2;
    (f(mid) > 0 ? low : high) = mid;
  }
  return (low + high) / 2;
}

// MSL's ZDiode characteristic, written out here from ZDiode.mo.
double zdiode_current(double v) {
  const double Ids = 1e-6, Vt = 0.04, Maxexp = 30, R = 1e8, Bv = 5.1, Ibv = 0.7, Nbv = 0.74;
  if (v > Maxexp * Vt) return Ids * (std::exp(Maxexp) * (1 + v / Vt - Maxexp) - 1) + v / R;
  if (v + Bv < -Maxexp * (Nbv * Vt))
    return -Ids - Ibv * std::exp(Maxexp) * (1 - (v + Bv) / (Nbv * Vt) - Maxexp) + v / R;
  return Ids * (std::exp(v / Vt) - 1) - Ibv * std::exp(-(v + Bv) / (Nbv * Vt)) + v / R;
}

TEST(ZDiode, FollowsMslsThreeWorkingAreas) {
  ComponentHarness h("ElectricalMagnetic.Analog.Semiconductors.ZDiode");
  EXPECT_EQ(h.parameter("Bv").unit, "V");
  EXPECT_EQ(h.parameter("Ibv").unit, "A");
  // v = -3 V (blocking), -5.1 V (the knee: i = -Ibv - Ids - 5.1/R = -0.70000105 A),
  // 0.6 V (forward), 1.5 V (forward, linearly continued), -7 V (breakdown, linear).
  for (double v : {-3.0, -5.1, 0.6, 1.5, -7.0}) {
    const double i = zdiode_current(v);
    set_one_port(h, v, i);
    h.set("LossPower", v * i);
    EXPECT_NEAR(h.max_residual(), 0.0, 1e-12 * (1 + std::abs(v * i))) << v;
  }
  EXPECT_NEAR(zdiode_current(-5.1), -0.70000105, 1e-9);
}

TEST(ZDiode, HoldsItsBreakdownVoltageUnderReverseCurrent) {
  // 12 V through 700 Ohm into the Z diode reversed (its n pin at the node):
  // the node settles where (12 - u)/700 = -i(-u), solved here by bisection:
  // u = 4.97435 V with I = 10.037 mA of reverse current, as the breakdown law
  // u = Bv + Nbv*Vt*ln(I/Ibv) = 5.1 - 0.0296*4.2449 = 4.97435 V gives.
  const AnalogRun run = run_circuit("zdiode", R"(
model: ZenerRegulator
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Semiconductors]
components:
  E: {type: ConstantVoltage, V: 12}
  R: {type: Resistor, R: 700}
  Z: {type: ZDiode}
  G: {type: Ground}
connections:
  - [E.p, R.p]
  - [R.n, Z.n]
  - [Z.p, E.n, G.p]
experiment: {startTime: 0, stopTime: 1, interval: 0.5}
outputs: [Z.v, Z.i, R.i]
)");
  // f(u) = (12 - u)/700 + i(-u), decreasing in u
  const double u = bisect([](double u) { return (12 - u) / 700 + zdiode_current(-u); }, 0.0, 12.0);
  EXPECT_NEAR(u, 4.97435, 1e-5);
  const double I = (12 - u) / 700;
  EXPECT_NEAR(u, 5.1 + 0.74 * 0.04 * std::log(I / 0.7), 1e-5);  // the breakdown law
  EXPECT_NEAR(final_value(run.table, "Z.v"), -u, 1e-9);
  EXPECT_NEAR(final_value(run.table, "Z.i"), -I, 1e-12);
  EXPECT_NEAR(final_value(run.table, "R.i"), I, 1e-12);
}

// MSL's NMOS (n_channel) and PMOS at pin voltages, with
// useTemperatureDependency = false: the protected variables and D.i.
struct MosPoint {
  double v, gds, ud, us, uds, ubs, ugst, id, Di;
};
struct Mos {
  bool n_channel;
  double W, L, Beta, Vt, K2, K5, dW, dL, RDS;
  MosPoint at(double Dv, double Gv, double Sv, double Bv) const {
    MosPoint m{};
    m.gds = 1 / RDS;
    m.v = Beta * (W + dW) / (L + dL);
    const bool reversed = n_channel ? Dv < Sv : Dv > Sv;
    m.ud = reversed ? Sv : Dv;
    m.us = reversed ? Dv : Sv;
    m.uds = m.ud - m.us;
    m.ubs = (n_channel ? Bv > m.us : Bv < m.us) ? 0 : Bv - m.us;
    m.ugst = (Gv - m.us - Vt + K2 * m.ubs) * K5;
    if (n_channel)
      m.id = m.ugst <= 0      ? m.uds * m.gds
             : m.ugst > m.uds ? m.v * m.uds * (m.ugst - m.uds / 2) + m.uds * m.gds
                              : m.v * m.ugst * m.ugst / 2 + m.uds * m.gds;
    else
      m.id = m.ugst >= 0      ? m.uds * m.gds
             : m.ugst < m.uds ? -m.v * m.uds * (m.ugst - m.uds / 2) + m.uds * m.gds
                              : -m.v * m.ugst * m.ugst / 2 + m.uds * m.gds;
    m.Di = reversed ? -m.id : m.id;
    return m;
  }
  double drain_current(double Dv, double Gv, double Sv, double Bv) const {
    return at(Dv, Gv, Sv, Bv).Di;
  }
};
const Mos nmos{true, 20e-6, 6e-6, 0.041e-3, 0.8, 1.144, 0.7311, -2.5e-6, -1.5e-6, 1e7};
const Mos pmos{false, 20e-6, 6e-6, 0.0105e-3, -1.0, 0.41, 0.839, -2.5e-6, -2.1e-6, 1e7};

void expect_mos_law(const std::string& type, const Mos& mos, double Dv, double Gv, double Sv,
                    double Bv) {
  ComponentHarness h("ElectricalMagnetic.Analog.Semiconductors." + type);
  const MosPoint m = mos.at(Dv, Gv, Sv, Bv);
  h.set("D.v", Dv);
  h.set("G.v", Gv);
  h.set("S.v", Sv);
  h.set("B.v", Bv);
  h.set("D.i", m.Di);
  h.set("S.i", -m.Di);
  h.set("G.i", 0.0);
  h.set("B.i", 0.0);
  h.set("LossPower", m.Di * (Dv - Sv));
  h.set("v", m.v);
  h.set("gds", m.gds);
  h.set("ud", m.ud);
  h.set("us", m.us);
  h.set("uds", m.uds);
  h.set("ubs", m.ubs);
  h.set("ugst", m.ugst);
  h.set("id", m.id);
  h.set("beta_t", mos.Beta);
  h.set("vt_t", mos.Vt);
  h.set("k2_t", mos.K2);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15) << type << " D " << Dv << " G " << Gv << " S " << Sv;
  h.set("id", m.id + 1e-6);  // the law of id is what is off
  EXPECT_NEAR(h.max_residual(), 1e-6, 1e-12) << type << " D " << Dv << " G " << Gv;
}

TEST(NMOS, FollowsMslsLawInEveryRegionAndEitherDirection) {
  ComponentHarness h("ElectricalMagnetic.Analog.Semiconductors.NMOS");
  EXPECT_EQ(h.parameter("Beta").unit, "A/V2");
  EXPECT_EQ(h.parameter("W").unit, "m");
  // cut off (G below Vt), saturation, linear region, drain below source,
  // bulk below source (raises the threshold).
  expect_mos_law("NMOS", nmos, 5.0, 0.5, 0.0, 0.0);
  expect_mos_law("NMOS", nmos, 5.0, 3.0, 0.0, 0.0);
  expect_mos_law("NMOS", nmos, 0.4, 3.0, 0.0, 0.0);
  expect_mos_law("NMOS", nmos, -1.0, 3.0, 0.5, -2.0);
  expect_mos_law("NMOS", nmos, 4.0, 3.0, 0.0, -1.0);
  // By hand: saturation at G = 3 V, S = B = 0: ugst = 2.2*0.7311 = 1.60842 V,
  // v = 0.041e-3*17.5/4.5 = 1.59444e-4 A/V2, id = v*ugst^2/2 + 5/RDS = 206.743 uA.
  EXPECT_NEAR(nmos.drain_current(5.0, 3.0, 0.0, 0.0), 2.067426e-4, 1e-10);
}

TEST(PMOS, FollowsMslsLawInEveryRegionAndEitherDirection) {
  expect_mos_law("PMOS", pmos, -5.0, -0.5, 0.0, 0.0);
  expect_mos_law("PMOS", pmos, -5.0, -3.0, 0.0, 0.0);
  expect_mos_law("PMOS", pmos, -0.4, -3.0, 0.0, 0.0);
  expect_mos_law("PMOS", pmos, 1.0, -3.0, -0.5, 2.0);
  expect_mos_law("PMOS", pmos, 0.0, 2.0, 5.0, 5.0);  // S at 5 V, G 3 V below: on
  // By hand: G = -3 V, S = B = 0, D = -5 V: ugst = (-3 + 1)*0.839 = -1.678 V,
  // v = 0.0105e-3*17.5/3.9 = 4.71154e-5 A/V2, id = -v*ugst^2/2 + uds/RDS, D.i = id = -66.83 uA.
  EXPECT_NEAR(pmos.drain_current(-5.0, -3.0, 0.0, 0.0), -6.68310e-5, 1e-10);
}

TEST(NMOS, DrainResistorOperatingPointMatchesTheHandSolution) {
  // VDD = 5 V through RD = 10 kOhm into the drain, the gate at 3 V, source and
  // bulk grounded: (5 - uds)/RD = id(uds); saturated (uds > ugst = 1.608 V), uds = 2.9346 V.
  const AnalogRun run = run_circuit("nmos", R"(
model: NmosDrainResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Semiconductors]
components:
  VDD: {type: ConstantVoltage, V: 5}
  VG: {type: ConstantVoltage, V: 3}
  RD: {type: Resistor, R: 10 kOhm}
  M: {type: NMOS}
  G: {type: Ground}
connections:
  - [VDD.p, RD.p]
  - [RD.n, M.D]
  - [VG.p, M.G]
  - [M.S, M.B, VDD.n, VG.n, G.p]
experiment: {startTime: 0, stopTime: 1, interval: 0.5}
outputs: [M.D.v, M.D.i, RD.i, M.LossPower]
)");
  const double uds = bisect(
      [](double u) { return (5 - u) / 10e3 - nmos.drain_current(u, 3.0, 0.0, 0.0); }, 0.0, 5.0);
  EXPECT_NEAR(uds, 2.93464, 1e-5);
  EXPECT_NEAR(final_value(run.table, "M.D.v"), uds, 1e-8);
  EXPECT_NEAR(final_value(run.table, "M.D.i"), (5 - uds) / 10e3, 1e-12);
  EXPECT_NEAR(final_value(run.table, "M.LossPower"), uds * (5 - uds) / 10e3, 1e-11);
}

TEST(NMOS, TemperatureDependencyShiftsBetaVtAndK2WithTheHeatPort) {
  // useTemperatureDependency = true brings the heat port (useHeatPort's
  // default); held at 400 K: beta_t = Beta*(400/300.15)^-1.5 = 0.6500*Beta,
  // vt_t = 0.8*(1 - 99.85*6.96e-3) = 0.244035 V, k2_t = 1.144*(1 + 99.85*6e-4).
  // The same drain-resistor circuit, with the bulk at -1 V so that k2_t counts.
  const AnalogRun run = run_circuit("nmos_hot", R"(
model: NmosHot
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Semiconductors,
       Thermal.HeatTransfer.Sources]
components:
  VDD: {type: ConstantVoltage, V: 5}
  VG: {type: ConstantVoltage, V: 2}
  VB: {type: ConstantVoltage, V: 1}
  RD: {type: Resistor, R: 10 kOhm}
  M: {type: NMOS, useTemperatureDependency: true}
  ambient: {type: FixedTemperature, T: 400}
  G: {type: Ground}
connections:
  - [VDD.p, RD.p]
  - [RD.n, M.D]
  - [VG.p, M.G]
  - [VB.n, M.B]
  - [M.S, VDD.n, VG.n, VB.p, G.p]
  - [M.heatPort, ambient.port]
experiment: {startTime: 0, stopTime: 1, interval: 0.5}
outputs: [M.D.v, M.vt_t, M.k2_t, M.beta_t, M.ubs, M.heatPort.Q_flow, M.LossPower]
)");
  const double dT = 400.0 - 300.15;
  Mos hot = nmos;
  hot.Beta = nmos.Beta * std::pow(400.0 / 300.15, -1.5);
  hot.Vt = nmos.Vt * (1 + dT * -6.96e-3);
  hot.K2 = nmos.K2 * (1 + dT * 6e-4);
  EXPECT_NEAR(hot.Vt, 0.244035, 1e-6);
  EXPECT_NEAR(final_value(run.table, "M.vt_t"), hot.Vt, 1e-12);
  EXPECT_NEAR(final_value(run.table, "M.k2_t"), hot.K2, 1e-12);
  EXPECT_NEAR(final_value(run.table, "M.beta_t"), hot.Beta, 1e-16);
  EXPECT_NEAR(final_value(run.table, "M.ubs"), -1.0, 1e-12);
  const double uds = bisect(
      [&](double u) { return (5 - u) / 10e3 - hot.drain_current(u, 2.0, 0.0, -1.0); }, 0.0, 5.0);
  EXPECT_NEAR(final_value(run.table, "M.D.v"), uds, 1e-8);
  // The loss leaves through the heat port into the ambient.
  const double loss = uds * (5 - uds) / 10e3;
  EXPECT_NEAR(final_value(run.table, "M.LossPower"), loss, 1e-11);
  EXPECT_NEAR(final_value(run.table, "M.heatPort.Q_flow"), -loss, 1e-11);
}

TEST(PMOS, DrainResistorOperatingPointMatchesTheHandSolution) {
  // The mirror image: source and bulk at 5 V, the gate at 2 V, the drain through
  // 10 kOhm to ground: -D.i = D.v/RD; saturated, D.v = 0.66764 V, 66.76 uA out of D.
  const AnalogRun run = run_circuit("pmos", R"(
model: PmosDrainResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Semiconductors]
components:
  VDD: {type: ConstantVoltage, V: 5}
  VG: {type: ConstantVoltage, V: 2}
  RD: {type: Resistor, R: 10 kOhm}
  M: {type: PMOS}
  G: {type: Ground}
connections:
  - [VDD.p, M.S, M.B]
  - [M.D, RD.p]
  - [VG.p, M.G]
  - [RD.n, VDD.n, VG.n, G.p]
experiment: {startTime: 0, stopTime: 1, interval: 0.5}
outputs: [M.D.v, M.D.i, RD.i]
)");
  const double vd =
      bisect([](double u) { return -pmos.drain_current(u, 2.0, 5.0, 5.0) - u / 10e3; }, 0.0, 5.0);
  EXPECT_NEAR(vd, 0.66764, 1e-5);
  EXPECT_NEAR(final_value(run.table, "M.D.v"), vd, 1e-8);
  EXPECT_NEAR(final_value(run.table, "RD.i"), vd / 10e3, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
