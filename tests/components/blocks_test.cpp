// Blocks.Sources and Blocks.Math: signal blocks, whose connectors are their values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

TEST(Constant, OutputsK) {
  ComponentHarness h("Blocks.Sources.Constant");
  h.set("y", 1.0);  // default k = 1
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("k", -3.5);
  EXPECT_DOUBLE_EQ(h.max_residual(), 4.5);
  h.set("y", -3.5);
  EXPECT_EQ(h.max_residual(123.0), 0.0);
}

TEST(Step, StepsFromOffsetByHeightAtStartTime) {
  ComponentHarness h("Blocks.Sources.Step");
  h.set("height", 2.0);
  h.set("offset", -1.0);
  h.set("startTime", 0.5);
  h.set("y", -1.0);
  EXPECT_EQ(h.max_residual(0.49), 0.0);
  EXPECT_DOUBLE_EQ(h.max_residual(0.5), 2.0);
  h.set("y", 1.0);
  EXPECT_EQ(h.max_residual(0.5), 0.0);
  EXPECT_EQ(h.max_residual(9.0), 0.0);
}

TEST(Sine, FollowsTheShiftedSine) {
  ComponentHarness h("Blocks.Sources.Sine");
  EXPECT_EQ(h.parameter("f").unit, "Hz");
  const double amplitude = 2.0, f = 3.0, phase = -0.7, offset = 0.5, start = 0.2;
  h.set("amplitude", amplitude);
  h.set("f", f);
  h.set("phase", phase);
  h.set("offset", offset);
  h.set("startTime", start);
  for (double t : {0.2, 0.31, 1.7}) {
    h.set("y", offset + amplitude * std::sin(2 * std::numbers::pi * f * (t - start) + phase));
    EXPECT_NEAR(h.max_residual(t), 0.0, 1e-12) << "t = " << t;
  }
  h.set("y", offset);
  EXPECT_EQ(h.max_residual(0.1), 0.0);
}

TEST(Sine, DefaultsToAUnitSineOfOneHertz) {
  ComponentHarness h("Blocks.Sources.Sine");
  h.set("y", 1.0);
  EXPECT_NEAR(h.max_residual(0.25), 0.0, 1e-15);
  h.set("y", 0.0);
  EXPECT_NEAR(h.max_residual(0.5), 0.0, 1e-15);
}

TEST(Gain, MultipliesItsInputByK) {
  ComponentHarness h("Blocks.Math.Gain");
  const model::Variable* u = h.component().find_child("u")->find_variable("");
  EXPECT_EQ(u->role, model::ConnectorRole::Input);
  h.set("k", 4.0);
  h.set("u", 2.5);
  h.set("y", 10.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("u", 2.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 2.0);
}

}  // namespace
}  // namespace causeway::components::testing
