// Thermal.HeatTransfer.Components.ThermalCollector: its equations with m
// ports (ComponentHarness, sized before configure()), and star networks of
// heat capacitors joined in a collector: energy conservation, the node
// temperature, the weighted mean and, for equal time constants, the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/components/component_harness.hpp"
#include "tests/components/thermal/thermal_run.hpp"

namespace causeway::components::testing {
namespace {

TEST(ThermalCollector, HasMPortsAtOneTemperatureWhoseFlowsBalance) {
  ComponentHarness h("Thermal.HeatTransfer.Components.ThermalCollector");  // m = 3
  for (int k = 1; k <= 3; ++k)
    ASSERT_NE(h.component().find_child("port_a[" + std::to_string(k) + "]"), nullptr);
  EXPECT_EQ(h.component().find_child("port_a[4]"), nullptr);
  EXPECT_EQ(h.equations().size(), 4u);  // one balance, m temperatures
  for (const char* port : {"port_a[1].T", "port_a[2].T", "port_a[3].T", "port_b.T"})
    h.set(port, 330.0);
  h.set("port_a[1].Q_flow", 50.0);
  h.set("port_a[2].Q_flow", -20.0);
  h.set("port_a[3].Q_flow", 5.0);
  h.set("port_b.Q_flow", -35.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("port_b.Q_flow", -30.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 5.0);
  h.set("port_b.Q_flow", -35.0);
  h.set("port_a[2].T", 331.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1.0);
}

TEST(ThermalCollector, TakesItsSizeFromM) {
  ComponentHarness h("Thermal.HeatTransfer.Components.ThermalCollector", [](model::Component& c) {
    c.find_parameter("m")->binding = symbolic::Expr(5.0);
  });
  EXPECT_NE(h.component().find_child("port_a[5]"), nullptr);
  EXPECT_EQ(h.equations().size(), 6u);
  EXPECT_EQ(h.connector_flow_and_input_count(), 6);
}

TEST(ThermalCollectorExample, EqualTimeConstantsRelaxToTheWeightedMean) {
  ResultTable t = simulate_netlist("examples/thermal/thermal_collector.yaml");
  ASSERT_EQ(t.row_count(), 1001u);
  const double C[] = {1000, 2000, 3000}, T0[] = {400, 300, 350}, tau = 100;
  const double mean = (C[0] * T0[0] + C[1] * T0[1] + C[2] * T0[2]) / (C[0] + C[1] + C[2]);
  EXPECT_NEAR(mean, 341.666667, 1e-6);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    double energy = 0.0;
    for (int k = 0; k < 3; ++k) {
      const std::string T = "C" + std::to_string(k + 1) + ".T";
      ASSERT_NEAR(t.value(r, T), mean + (T0[k] - mean) * std::exp(-time / tau), 1e-5)
          << T << " at " << time;
      energy += C[k] * t.value(r, T);
    }
    ASSERT_NEAR(energy, 6000 * mean, 1e-5) << time;  // J, relative 5e-12
    ASSERT_NEAR(t.value(r, "node.T"), mean, 1e-7) << time;
    // The conductors' flows into the collector balance; the sensor takes none.
    ASSERT_NEAR(t.value(r, "G1.Q_flow") + t.value(r, "G2.Q_flow") + t.value(r, "G3.Q_flow"), 0.0,
                1e-6)
        << time;
    ASSERT_EQ(t.value(r, "collector.port_b.Q_flow"), 0.0);
  }
  EXPECT_NEAR(t.value(100, "C1.T"), 363.1263, 1e-4);
  EXPECT_NEAR(t.value(0, "G1.Q_flow"), 583.3333, 1e-4);
}

TEST(ThermalCollectorNetwork, UnequalTimeConstantsKeepEnergyAndTheNodeAtTheGWeightedMean) {
  ResultTable t = simulate_netlist("tests/components/thermal/netlists/collector_unequal.yaml");
  ASSERT_EQ(t.row_count(), 601u);
  const double C[] = {500, 4000, 1000}, G[] = {10, 20, 40}, T0[] = {400, 300, 350};
  const double energy0 = C[0] * T0[0] + C[1] * T0[1] + C[2] * T0[2];
  const double mean = energy0 / (C[0] + C[1] + C[2]);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double T1 = t.value(r, "C1.T"), T2 = t.value(r, "C2.T"), T3 = t.value(r, "C3.T");
    ASSERT_NEAR(C[0] * T1 + C[1] * T2 + C[2] * T3, energy0, 1e-5) << t.time(r);
    const double node = (G[0] * T1 + G[1] * T2 + G[2] * T3) / (G[0] + G[1] + G[2]);
    // The node is an algebraic unknown, solved to the integrator's tolerance.
    ASSERT_NEAR(t.value(r, "collector.port_b.T"), node, 1e-7) << t.time(r);
    for (int k = 1; k <= 3; ++k) {
      const std::string port = "collector.port_a[" + std::to_string(k) + "]";
      ASSERT_NEAR(t.value(r, port + ".T"), node, 1e-7) << t.time(r);
      // Heat into the collector's port k is what conductor k carries: G_k*(T_k - T_node).
      const double Tk = t.value(r, "C" + std::to_string(k) + ".T");
      ASSERT_NEAR(t.value(r, port + ".Q_flow"), G[k - 1] * (Tk - node), 1e-5) << t.time(r);
    }
  }
  // The start: T_node = (4000 + 6000 + 14000)/70 = 342.857 K; body 1 loses 10*(400 - 342.857) W.
  EXPECT_NEAR(t.value(0, "collector.port_b.T"), 2400.0 / 7.0, 1e-9);
  EXPECT_NEAR(t.value(0, "collector.port_a[1].Q_flow"), 10 * (400 - 2400.0 / 7.0), 1e-9);
  const std::size_t last = t.row_count() - 1;
  for (const char* T : {"C1.T", "C2.T", "C3.T"}) EXPECT_NEAR(t.value(last, T), mean, 1e-6) << T;
  EXPECT_NEAR(mean, 318.181818, 1e-6);
}

}  // namespace
}  // namespace causeway::components::testing
