// Blocks.Math: the equations of Add, Add3, Product, Division, Feedback, Abs,
// Sqrt, Max and Min, evaluated through ComponentHarness.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

TEST(Add, WeightsBothInputs) {
  ComponentHarness h("Blocks.Math.Add");
  h.set("u1", 3.0);
  h.set("u2", 4.0);
  h.set("y", 7.0);  // defaults k1 = k2 = +1
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("k1", 2.0);
  h.set("k2", -0.5);
  h.set("y", 4.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("y", 5.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 1.0);
}

TEST(Add3, WeightsThreeInputs) {
  ComponentHarness h("Blocks.Math.Add3");
  h.set("u1", 1.0);
  h.set("u2", 2.0);
  h.set("u3", 3.0);
  h.set("y", 6.0);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("k1", 10.0);
  h.set("k2", -1.0);
  h.set("k3", 0.5);
  h.set("y", 9.5);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(Product, MultipliesTheInputs) {
  ComponentHarness h("Blocks.Math.Product");
  h.set("u1", -1.5);
  h.set("u2", 4.0);
  h.set("y", -6.0);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(Division, DividesTheFirstInputByTheSecond) {
  ComponentHarness h("Blocks.Math.Division");
  h.set("u1", 3.0);
  h.set("u2", 4.0);
  h.set("y", 0.75);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("y", 1.0);
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.25);
}

TEST(Feedback, SubtractsTheFeedbackFromTheCommand) {
  ComponentHarness h("Blocks.Math.Feedback");
  h.set("u1", 5.0);
  h.set("u2", 7.0);
  h.set("y", -2.0);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(Abs, GivesTheMagnitudeWithAndWithoutEvents) {
  ComponentHarness h("Blocks.Math.Abs");
  for (double generate : {0.0, 1.0}) {
    h.set("generateEvent", generate);
    for (double u : {-2.5, 0.0, 3.0}) {
      h.set("u", u);
      h.set("y", std::fabs(u));
      EXPECT_EQ(h.max_residual(), 0.0) << "u = " << u;
    }
  }
}

TEST(Sqrt, GivesTheSquareRoot) {
  ComponentHarness h("Blocks.Math.Sqrt");
  h.set("u", 2.25);
  h.set("y", 1.5);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(MaxAndMin, PassTheLargestAndTheSmallest) {
  ComponentHarness max("Blocks.Math.Max"), min("Blocks.Math.Min");
  for (auto* h : {&max, &min}) {
    h->set("u1", -1.0);
    h->set("u2", 2.0);
  }
  max.set("y", 2.0);
  min.set("y", -1.0);
  EXPECT_EQ(max.max_residual(), 0.0);
  EXPECT_EQ(min.max_residual(), 0.0);
}

}  // namespace
}  // namespace causeway::components::testing
