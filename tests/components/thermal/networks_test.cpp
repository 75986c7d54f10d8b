// Small heat networks simulated end to end (netlists in netlists/), against
// closed-form solutions, the Stefan-Boltzmann law and energy conservation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/components/thermal/thermal_run.hpp"

namespace causeway::components::testing {
namespace {

constexpr double kSigma = 5.670374419e-8;
constexpr double kBoltzmann = 1.380649e-23;
constexpr double kElementaryCharge = 1.602176634e-19;

TEST(RadiationNetwork, InitialRateIsGrSigmaTimesTheDifferenceOfFourthPowers) {
  ResultTable table = simulate_netlist("tests/components/thermal/netlists/radiation.yaml");
  ASSERT_EQ(table.row_count(), 2001u);
  double Q0 = 0.01 * kSigma * (std::pow(1000.0, 4) - std::pow(300.0, 4));
  EXPECT_NEAR(Q0, 562.44444, 1e-5);
  EXPECT_NEAR(table.value(0, "Rad.Q_flow"), Q0, 1e-9 * Q0);
  EXPECT_NEAR(table.value(0, "A.der_T"), -Q0 / 1000, 1e-12);
  EXPECT_NEAR(table.value(0, "B.der_T"), Q0 / 500, 1e-12);
  // The temperatures themselves start with that slope: a one-sided difference
  // over the first 10 ms differs from it by h/2*T''(0) = 6.7e-6 K/s, where
  // T''(0) = -4*Gr*sigma*(Ta^3*Ta' - Tb^3*Tb')/Ca = 1.35e-3 K/s^2.
  double slope = (table.value(1, "A.T") - table.value(0, "A.T")) / table.time(1);
  EXPECT_NEAR(slope, -Q0 / 1000, 2e-4);
  // Energy is conserved throughout, and the flow is always the radiation law
  // at the current temperatures.
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double Ta = table.value(k, "A.T"), Tb = table.value(k, "B.T");
    ASSERT_NEAR(1000 * Ta + 500 * Tb, 1000 * 1000.0 + 500 * 300.0, 1e-4) << "t = " << table.time(k);
    double Q = 0.01 * kSigma * (std::pow(Ta, 4) - std::pow(Tb, 4));
    ASSERT_NEAR(table.value(k, "Rad.Q_flow"), Q, 1e-8 * Q0) << "t = " << table.time(k);
    ASSERT_NEAR(table.value(k, "A.der_T"), -Q / 1000, 1e-9) << "t = " << table.time(k);
  }
  // Heat flows from hot to cold: A cools, B warms, monotonically.
  for (std::size_t k = 1; k < table.row_count(); ++k) {
    ASSERT_LT(table.value(k, "A.T"), table.value(k - 1, "A.T"));
    ASSERT_GT(table.value(k, "B.T"), table.value(k - 1, "B.T"));
  }
}

TEST(HeatFlowSources, FixedHeatFlowIntoACapacitorIsALinearRamp) {
  ResultTable table = simulate_netlist("tests/components/thermal/netlists/heat_flow_sources.yaml");
  ASSERT_EQ(table.row_count(), 201u);
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    ASSERT_NEAR(table.value(k, "Ramp.T"), 300 + 0.5 * t, 1e-7) << "t = " << t;
    // C*der(T) = Q_flow*(1 + alpha*(T - T_ref)) grows exponentially.
    ASSERT_NEAR(table.value(k, "Growth.T"), 300 + 100 * (std::exp(0.005 * t) - 1), 1e-5)
        << "t = " << t;
  }
  EXPECT_NEAR(table.value(200, "Ramp.T"), 310.0, 1e-7);
}

TEST(HeatFlowSources, PrescribedHeatFlowAndTheSensorsSeeTheSameRamp) {
  ResultTable table = simulate_netlist("tests/components/thermal/netlists/heat_flow_sources.yaml");
  ASSERT_EQ(table.row_count(), 201u);
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    double T = table.value(k, "Driven.T");
    ASSERT_NEAR(T, 300 + 0.5 * t, 1e-7) << "t = " << t;
    ASSERT_NEAR(table.value(k, "Flow.Q_flow"), 5.0, 1e-9) << "t = " << t;
    ASSERT_NEAR(table.value(k, "Sensor.T"), T, 1e-9) << "t = " << t;
    ASSERT_NEAR(table.value(k, "SensorC.T"), T - 273.15, 1e-9) << "t = " << t;
  }
}

TEST(ConvectionAndResistor, FirstOrderResponsesToASineAndToAStep) {
  ResultTable table =
      simulate_netlist("tests/components/thermal/netlists/convection_and_resistor.yaml");
  ASSERT_EQ(table.row_count(), 601u);
  double tau = 10.0, w = 2 * std::numbers::pi * 0.05, wt = w * tau;
  // The global error of this rtol = 1e-8 run reaches 1.5e-5 K (5e-8 of 300 K)
  // on the sine response: bound 5e-5 K.
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    double conv = 300 + 10 / (1 + wt * wt) *
                            (std::sin(w * t) - wt * std::cos(w * t) + wt * std::exp(-t / tau));
    double fluid = 300 + 10 * std::sin(w * t);
    ASSERT_NEAR(table.value(k, "Conv.T"), conv, 5e-5) << "t = " << t;
    // Q_flow from solid to fluid = Gc*(solid.T - fluid.T).
    ASSERT_NEAR(table.value(k, "Convection.Q_flow"), 2 * (table.value(k, "Conv.T") - fluid), 1e-6)
        << "t = " << t;
    ASSERT_NEAR(table.value(k, "Res.T"), 350 - 50 * std::exp(-t / tau), 1e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "Resistor.Q_flow"), (350 - table.value(k, "Res.T")) / 0.5, 1e-6)
        << "t = " << t;
  }
}

// MSL 4.0 HeatingDiode current at voltage v and temperature T, default parameters.
double diode_current(double v, double T) {
  double vt = kBoltzmann * T / kElementaryCharge;
  double x = v / vt;
  double e = x > 15 ? std::exp(15.0) * (1 + x - 15) : std::exp(x);
  return 1e-6 * (e - 1) * std::pow(T / 300.15, 3) * std::exp((T / 300.15 - 1) * 1.11 / vt) +
         v / 1e8;
}

// The diode voltage with 1 V through 100 Ohm: (1 - v)/100 = i(v, T), by bisection.
double operating_voltage(double T) {
  double low = 0, high = 1;
  for (int k = 0; k < 200; ++k) {
    double mid = 0.5 * (low + high);
    ((1 - mid) / 100 > diode_current(mid, T) ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

TEST(HeatingDiodeCircuit, OperatingPointFollowsTheJunctionTemperature) {
  ResultTable table = simulate_netlist("tests/components/thermal/netlists/heating_diode.yaml");
  ASSERT_EQ(table.row_count(), 301u);
  for (std::size_t k = 0; k < table.row_count(); ++k) {
    double T = table.value(k, "C.T");
    double v = operating_voltage(T);
    ASSERT_NEAR(table.value(k, "D.v"), v, 1e-7) << "t = " << table.time(k);
    ASSERT_NEAR(table.value(k, "D.i"), (1 - v) / 100, 1e-9) << "t = " << table.time(k);
    ASSERT_NEAR(table.value(k, "D.LossPower"), table.value(k, "D.v") * table.value(k, "D.i"),
                1e-12);
  }
  // The junction warms until the conductor carries the loss power away.
  std::size_t last = table.row_count() - 1;
  double T_end = table.value(last, "C.T");
  EXPECT_GT(T_end, 300.15 + 1.0);
  EXPECT_NEAR(table.value(last, "G.Q_flow"), table.value(last, "D.LossPower"),
              1e-3 * table.value(last, "D.LossPower"));
  EXPECT_NEAR(1e-3 * (T_end - 300.15), table.value(last, "D.LossPower"),
              1e-3 * table.value(last, "D.LossPower"));
  // A warmer junction conducts at a lower voltage.
  EXPECT_LT(table.value(last, "D.v"), table.value(0, "D.v"));
}

}  // namespace
}  // namespace causeway::components::testing
