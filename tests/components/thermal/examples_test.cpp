// End to end: examples/thermal/two_capacitors.yaml against its closed-form
// solution and examples/thermal/heating_resistor.yaml against its steady state
// and the energy balance (both stated in the netlists' header comments).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/components/thermal/thermal_run.hpp"

namespace causeway::components::testing {
namespace {

// two_capacitors.yaml: C1 = 15 J/K at 373.15 K, C2 = 5 J/K at 273.15 K, G = 10 W/K.
struct TwoCapacitors {
  double C1 = 15, C2 = 5, G = 10, T1_0 = 373.15, T2_0 = 273.15;
  double final_temperature() const { return (C1 * T1_0 + C2 * T2_0) / (C1 + C2); }
  double tau() const { return C1 * C2 / (G * (C1 + C2)); }
  double T1(double t) const {
    return final_temperature() + (T1_0 - final_temperature()) * std::exp(-t / tau());
  }
  double T2(double t) const {
    return final_temperature() + (T2_0 - final_temperature()) * std::exp(-t / tau());
  }
};

TEST(TwoCapacitorsExample, ApproachesTheWeightedMeanExponentially) {
  ResultTable table = simulate_netlist("examples/thermal/two_capacitors.yaml");
  EXPECT_EQ(table.names(),
            (std::vector<std::string>{"time", "C1.T", "C2.T", "G.Q_flow", "G.dT", "dT.T_rel"}));
  ASSERT_EQ(table.row_count(), 301u);  // 0 .. 3 s every 10 ms
  TwoCapacitors model;
  EXPECT_DOUBLE_EQ(model.final_temperature(), 348.15);
  EXPECT_DOUBLE_EQ(model.tau(), 0.375);
  // tolerance 1e-8 relative on ~350 K: global errors of a few 1e-6 K.
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    double dT = model.T1(t) - model.T2(t);
    ASSERT_NEAR(table.value(k, "C1.T"), model.T1(t), 2e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "C2.T"), model.T2(t), 2e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "G.dT"), dT, 4e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "dT.T_rel"), dT, 4e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "G.Q_flow"), model.G * dT, 4e-4) << "t = " << t;
    // Energy is conserved at every row, to rounding of the stored values.
    ASSERT_NEAR(model.C1 * table.value(k, "C1.T") + model.C2 * table.value(k, "C2.T"),
                model.C1 * model.T1_0 + model.C2 * model.T2_0, 1e-6)
        << "t = " << t;
  }
  // The values quoted in the netlist.
  EXPECT_NEAR(table.value(0, "C1.T"), 373.15, 1e-12);
  EXPECT_NEAR(table.value(0, "C2.T"), 273.15, 1e-12);
  EXPECT_NEAR(model.T1(model.tau()), 357.347, 1e-3);
  EXPECT_NEAR(model.T2(model.tau()), 320.559, 1e-3);
  EXPECT_NEAR(table.value(300, "C1.T"), 348.15, 0.03);
  EXPECT_NEAR(table.value(300, "C2.T"), 348.15, 0.03);
}

// heating_resistor.yaml: V = 10 V, R_ref = 10 Ohm, alpha = 0.004 1/K,
// T_ref = T_amb = 293.15 K, C = 20 J/K, G = 0.5 W/K.
constexpr double kC = 20, kG = 0.5, kT0 = 293.15;

TEST(HeatingResistorExample, ReachesTheSteadyStateOfTheElectroThermalBalance) {
  ResultTable table = simulate_netlist("examples/thermal/heating_resistor.yaml");
  ASSERT_EQ(table.row_count(), 6001u);  // 0 .. 600 s every 0.1 s
  // G*x*(1 + alpha*x) = V^2/R_ref with x = T - T_amb.
  double x = (std::sqrt(0.5 * 0.5 + 4 * 0.5 * 0.004 * 10) - 0.5) / (2 * 0.5 * 0.004);
  EXPECT_NEAR(x, 18.614066, 1e-6);
  std::size_t last = table.row_count() - 1;
  EXPECT_NEAR(table.value(last, "C.T"), kT0 + x, 1e-4);
  EXPECT_NEAR(table.value(last, "R.R"), 10 * (1 + 0.004 * x), 1e-5);
  EXPECT_NEAR(table.value(last, "R.LossPower"), kG * x, 1e-4);
  EXPECT_NEAR(table.value(last, "Gamb.Q_flow"), table.value(last, "R.LossPower"), 1e-4);
  // At the start the resistor is at T_ref: 10 V over 10 Ohm, 1 A and 10 W.
  EXPECT_NEAR(table.value(0, "R.i"), 1.0, 1e-9);
  EXPECT_NEAR(table.value(0, "R.LossPower"), 10.0, 1e-8);
  EXPECT_NEAR(table.value(0, "Gamb.Q_flow"), 0.0, 1e-8);
}

TEST(HeatingResistorExample, ElectricalEnergyIsStoredOrConductedAway) {
  ResultTable table = simulate_netlist("examples/thermal/heating_resistor.yaml");
  ASSERT_EQ(table.row_count(), 6001u);
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    // The source delivers what the resistor dissipates: -V.v*V.i = R.LossPower,
    // and the resistor obeys its temperature law.
    ASSERT_NEAR(-table.value(k, "V.v") * table.value(k, "V.i"), table.value(k, "R.LossPower"),
                1e-9);
    ASSERT_NEAR(table.value(k, "R.R"), 10 * (1 + 0.004 * (table.value(k, "C.T") - kT0)), 1e-9);
  }
  // At several times: int(LossPower) = C*(T(t) - T0) + int(Gamb.Q_flow), by
  // the trapezoidal rule over the 0.1 s rows (its error here is ~1e-8 relative).
  double electrical = 0, conducted = 0;
  for (std::size_t k = 1; k < table.row_count(); ++k) {
    double h = table.time(k) - table.time(k - 1);
    electrical += 0.5 * h * (table.value(k, "R.LossPower") + table.value(k - 1, "R.LossPower"));
    conducted += 0.5 * h * (table.value(k, "Gamb.Q_flow") + table.value(k - 1, "Gamb.Q_flow"));
    if (k % 500 != 0) continue;
    double stored = kC * (table.value(k, "C.T") - table.value(0, "C.T"));
    ASSERT_NEAR(stored + conducted, electrical, 1e-4 * electrical) << "t = " << table.time(k);
  }
  EXPECT_NEAR(electrical, integral(table, "R.LossPower"), 1e-9 * electrical);
  // Over 600 s most of the energy left through the conductor.
  EXPECT_GT(conducted, 0.9 * electrical);
}

}  // namespace
}  // namespace causeway::components::testing
