// Blocks.Math.Sum and Blocks.Math.MultiProduct: inputs sized by a parameter
// (ComponentHarness, sized before configure()) and examples/blocks/sum_vector.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/error.hpp"
#include "tests/components/blocks/simulation.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

std::function<void(model::Component&)> sized(const char* size_name, double size) {
  return [size_name, size](model::Component& c) {
    c.find_parameter(size_name)->binding = symbolic::Expr(size);
  };
}

TEST(Sum, ByDefaultPassesItsOneInput) {
  ComponentHarness h("Blocks.Math.Sum");
  ASSERT_NE(h.component().find_child("u[1]"), nullptr);
  EXPECT_EQ(h.component().find_child("u[2]"), nullptr);
  h.set("u[1]", 3.5);
  h.set("y", 3.5);  // nin = 1, k = ones(1)
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(Sum, AddsNinInputsWithUnitCoefficients) {
  ComponentHarness h("Blocks.Math.Sum", sized("nin", 3));
  EXPECT_NE(h.component().find_child("u[3]"), nullptr);
  EXPECT_EQ(h.connector_flow_and_input_count(), 3);
  h.set("u[1]", 1.0);
  h.set("u[2]", 2.0);
  h.set("u[3]", 4.0);
  h.set("y", 7.0);  // k = ones(3): the default {1} is widened
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(Sum, WeightsEachInputWithItsCoefficient) {
  ComponentHarness h("Blocks.Math.Sum", [](model::Component& c) {
    sized("nin", 3)(c);
    c.find_array("k")->assign_vector(
        {symbolic::Expr(2.0), symbolic::Expr(-1.0), symbolic::Expr(0.5)});
  });
  h.set("u[1]", 1.0);
  h.set("u[2]", 2.0);
  h.set("u[3]", 4.0);
  h.set("y", 2.0);  // 2*1 - 1*2 + 0.5*4
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("y", 2.5);
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.5);
}

TEST(Sum, RejectsACoefficientVectorOfAnotherSize) {
  EXPECT_THROW(ComponentHarness("Blocks.Math.Sum",
                                [](model::Component& c) {
                                  sized("nin", 3)(c);
                                  model::ArrayParameter& k = *c.find_array("k");
                                  k.assign_vector({symbolic::Expr(1.0), symbolic::Expr(2.0)});
                                  k.where = {"test.yaml", 1, 1};  // given by the netlist
                                }),
               ModelError);
}

TEST(MultiProduct, MultipliesItsInputsAndIsZeroWithoutAny) {
  ComponentHarness none("Blocks.Math.MultiProduct");  // nu = 0
  none.set("y", 0.0);
  EXPECT_EQ(none.max_residual(), 0.0);
  ComponentHarness h("Blocks.Math.MultiProduct", sized("nu", 3));
  h.set("u[1]", 1.5);
  h.set("u[2]", -2.0);
  h.set("u[3]", 4.0);
  h.set("y", -12.0);
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(SumVectorExample, IsTheWeightedSumAndTheSquareOnEveryRow) {
  e2e::CsvTable t = simulate_netlist("examples/blocks/sum_vector.yaml");
  ASSERT_EQ(t.row_count(), 201u);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r), s = std::sin(2 * std::numbers::pi * time);
    ASSERT_NEAR(t.value(r, "mix.y"), 2 * s - 3 * std::min(time, 1.0) + 2.0, 1e-9) << time;
    ASSERT_NEAR(t.value(r, "power.y"), s * s, 1e-12) << time;
    ASSERT_NEAR(t.value(r, "check"), 2.0 - 3 * std::min(time, 1.0), 1e-9) << time;
  }
  EXPECT_NEAR(t.value_at(0.25, "mix.y"), 3.25, 1e-9);
  EXPECT_NEAR(t.value_at(2.0, "mix.y"), -1.0, 1e-9);
}

}  // namespace
}  // namespace causeway::components::testing
