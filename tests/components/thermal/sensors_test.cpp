// Thermal.HeatTransfer.Sensors and Celsius.TemperatureSensor: ideal sensors,
// outputs with their units, no heat taken from the network.
#include <gtest/gtest.h>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

const model::Variable& output(ComponentHarness& h, const std::string& name) {
  const model::Variable& value = *h.component().find_child(name)->variables().front();
  EXPECT_EQ(value.role, model::ConnectorRole::Output);
  return value;
}

TEST(TemperatureSensor, OutputsThePortTemperatureInKelvin) {
  ComponentHarness h("Thermal.HeatTransfer.Sensors.TemperatureSensor");
  EXPECT_EQ(output(h, "T").unit, "K");
  ASSERT_EQ(h.equations().size(), 2u);
  h.set("port.T", 350.0);
  h.set("T", 350.0);
  h.set("port.Q_flow", 0.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("port.Q_flow", 0.25);  // takes no heat
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.25);
}

TEST(CelsiusTemperatureSensor, OutputsThePortTemperatureInDegreeCelsius) {
  ComponentHarness h("Thermal.HeatTransfer.Celsius.TemperatureSensor");
  EXPECT_EQ(output(h, "T").unit, "degC");
  ASSERT_EQ(h.equations().size(), 2u);
  h.set("port.T", 373.15);
  h.set("T", 100.0);
  h.set("port.Q_flow", 0.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
  h.set("port.T", 273.15);
  h.set("T", 0.0);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-12);
  h.set("T", 273.15);  // not Kelvin
  EXPECT_NEAR(h.max_residual(), 273.15, 1e-12);
}

TEST(RelTemperatureSensor, OutputsTheTemperatureDifference) {
  ComponentHarness h("Thermal.HeatTransfer.Sensors.RelTemperatureSensor");
  EXPECT_EQ(output(h, "T_rel").unit, "K");
  ASSERT_EQ(h.equations().size(), 3u);
  h.set("port_a.T", 320.0);
  h.set("port_b.T", 300.0);
  h.set("T_rel", 20.0);
  h.set("port_a.Q_flow", 0.0);
  h.set("port_b.Q_flow", 0.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("T_rel", -20.0);  // port_a minus port_b, not the reverse
  EXPECT_DOUBLE_EQ(h.max_residual(), 40.0);
}

TEST(HeatFlowSensor, OutputsTheHeatFlowFromPort_aToPort_b) {
  ComponentHarness h("Thermal.HeatTransfer.Sensors.HeatFlowSensor");
  EXPECT_EQ(output(h, "Q_flow").unit, "W");
  ASSERT_EQ(h.equations().size(), 3u);
  h.set("port_a.T", 310.0);
  h.set("port_b.T", 310.0);
  h.set("port_a.Q_flow", 6.0);
  h.set("port_b.Q_flow", -6.0);
  h.set("Q_flow", 6.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("port_b.T", 309.0);  // no temperature drop
  EXPECT_DOUBLE_EQ(h.max_residual(), 1.0);
  h.set("port_b.T", 310.0);
  h.set("Q_flow", -6.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 12.0);
}

}  // namespace
}  // namespace causeway::components::testing
