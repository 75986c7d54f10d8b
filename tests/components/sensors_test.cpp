// ElectricalMagnetic.Analog.Sensors: ideal meters and their output signals.
#include <gtest/gtest.h>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

const model::Variable& output_signal(ComponentHarness& h, const std::string& connector) {
  model::Component* c = h.component().find_child(connector);
  EXPECT_NE(c, nullptr);
  EXPECT_TRUE(c->is_connector());
  const model::Variable* value = c->find_variable("");
  EXPECT_NE(value, nullptr);
  return *value;
}

TEST(VoltageSensor, OutputsTheVoltageAndDrawsNoCurrent) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sensors.VoltageSensor");
  const model::Variable& v = output_signal(h, "v");
  EXPECT_EQ(v.role, model::ConnectorRole::Output);
  EXPECT_EQ(v.unit, "V");
  h.set("p.v", 7.0);
  h.set("n.v", 2.0);
  h.set("p.i", 0.0);
  h.set("n.i", 0.0);
  h.set("v", 5.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("v", -5.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 10.0);
  h.set("v", 5.0);
  h.set("p.i", 1e-3);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1e-3);
}

TEST(CurrentSensor, OutputsTheCurrentAndDropsNoVoltage) {
  ComponentHarness h("ElectricalMagnetic.Analog.Sensors.CurrentSensor");
  const model::Variable& i = output_signal(h, "i");
  EXPECT_EQ(i.role, model::ConnectorRole::Output);
  EXPECT_EQ(i.unit, "A");
  h.set("p.v", 3.0);
  h.set("n.v", 3.0);
  h.set("p.i", 0.25);
  h.set("n.i", -0.25);
  h.set("i", 0.25);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("i", -0.25);
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.5);
  h.set("i", 0.25);
  h.set("n.v", 2.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1.0);
}

}  // namespace
}  // namespace causeway::components::testing
