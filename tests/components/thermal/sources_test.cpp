// Thermal.HeatTransfer.Sources: fixed and prescribed temperatures and heat
// flows, with the sign convention of MSL (a positive Q_flow heats the network,
// so the port's flow, into the source, is negative).
#include <gtest/gtest.h>

#include "core/symbolic/analysis.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

double default_value(const model::Parameter& p) {
  return symbolic::evaluate(p.binding, [](symbolic::SymbolId) -> double {
    throw std::invalid_argument("default is not a number");
  });
}

TEST(FixedTemperature, HoldsItsPortAtT) {
  ComponentHarness h("Thermal.HeatTransfer.Sources.FixedTemperature");
  EXPECT_EQ(h.parameter("T").unit, "K");
  EXPECT_EQ(default_value(h.parameter("T")), 293.15);
  ASSERT_EQ(h.equations().size(), 1u);
  h.set("port.Q_flow", -12.0);  // any heat flow
  h.set("port.T", 293.15);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("T", 400.0);
  h.set("port.T", 399.5);
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.5);
}

TEST(PrescribedTemperature, HoldsItsPortAtTheInput) {
  ComponentHarness h("Thermal.HeatTransfer.Sources.PrescribedTemperature");
  ASSERT_EQ(h.equations().size(), 1u);
  const model::Variable* T = h.component().find_child("T")->variables().front().get();
  EXPECT_EQ(T->role, model::ConnectorRole::Input);
  EXPECT_EQ(T->unit, "K");
  h.set("T", 310.0);
  h.set("port.T", 310.0);
  h.set("port.Q_flow", 3.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("port.T", 311.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1.0);
}

TEST(FixedHeatFlow, DeclaresTheMslParameters) {
  ComponentHarness h("Thermal.HeatTransfer.Sources.FixedHeatFlow");
  EXPECT_EQ(h.parameter("Q_flow").unit, "W");
  EXPECT_EQ(h.parameter("T_ref").unit, "K");
  EXPECT_EQ(default_value(h.parameter("T_ref")), 293.15);
  EXPECT_EQ(h.parameter("alpha").unit, "1/K");
  EXPECT_EQ(default_value(h.parameter("alpha")), 0.0);
}

TEST(FixedHeatFlow, DeliversQ_flowScaledWithThePortTemperature) {
  ComponentHarness h("Thermal.HeatTransfer.Sources.FixedHeatFlow");
  ASSERT_EQ(h.equations().size(), 1u);
  h.set("Q_flow", 50.0);
  h.set("port.T", 350.0);
  h.set("port.Q_flow", -50.0);  // alpha = 0: independent of the temperature
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("alpha", 0.01);
  h.set("T_ref", 300.0);
  h.set("port.Q_flow", -75.0);  // -50*(1 + 0.01*(350 - 300))
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
  h.set("port.Q_flow", -50.0);
  EXPECT_NEAR(h.max_residual(), 25.0, 1e-12);
}

TEST(PrescribedHeatFlow, DeliversTheInputScaledWithThePortTemperature) {
  ComponentHarness h("Thermal.HeatTransfer.Sources.PrescribedHeatFlow");
  ASSERT_EQ(h.equations().size(), 1u);
  const model::Variable* Q_flow = h.component().find_child("Q_flow")->variables().front().get();
  EXPECT_EQ(Q_flow->role, model::ConnectorRole::Input);
  EXPECT_EQ(Q_flow->unit, "W");
  EXPECT_EQ(default_value(h.parameter("T_ref")), 293.15);
  h.set("Q_flow", 20.0);
  h.set("alpha", -0.002);
  h.set("port.T", 393.15);
  h.set("port.Q_flow", -16.0);  // -20*(1 - 0.002*100)
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
  h.set("port.Q_flow", 16.0);
  EXPECT_NEAR(h.max_residual(), 32.0, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
