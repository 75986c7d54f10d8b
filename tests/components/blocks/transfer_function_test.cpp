// Blocks.Continuous.TransferFunction: its controller canonical form
// (ComponentHarness, sized before configure()) and step responses simulated
// through the pipeline against the analytic ones.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/common/error.hpp"
#include "tests/components/blocks/simulation.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

using std::numbers::pi;

// Gives the arrays b and a before configure() sizes the block.
std::function<void(model::Component&)> coefficients(std::vector<double> b, std::vector<double> a) {
  return [b, a](model::Component& c) {
    c.find_array("b")->assign_vector(std::vector<symbolic::Expr>(b.begin(), b.end()));
    c.find_array("a")->assign_vector(std::vector<symbolic::Expr>(a.begin(), a.end()));
  };
}

TEST(TransferFunction, ByDefaultIsAUnitGainWithoutStates) {
  ComponentHarness h("Blocks.Continuous.TransferFunction");
  EXPECT_EQ(h.equations().size(), 1u);
  EXPECT_EQ(h.component().find_variable("x[1]"), nullptr);
  h.set("u", 2.5);
  h.set("y", 2.5);  // b = {1}, a = {1}: y = d*u with d = 1
  EXPECT_EQ(h.max_residual(), 0.0);
}

TEST(TransferFunction, ALeadIsTheScaledCanonicalForm) {
  // (2*s + 4)/(s + 3): na = nb = 2, d = 2, a_end = 3.
  ComponentHarness h("Blocks.Continuous.TransferFunction", coefficients({2, 4}, {1, 3}));
  ASSERT_NE(h.component().find_variable("x[1]"), nullptr);
  ASSERT_NE(h.component().find_variable("x_scaled[1]"), nullptr);
  EXPECT_EQ(h.component().find_variable("x[2]"), nullptr);
  EXPECT_EQ(h.equations().size(), 3u);  // der(x_scaled[1]), y, x
  const double u = 1.0, xs = 0.6;
  h.set("u", u);
  h.set("x_scaled[1]", xs);
  h.set("der(x_scaled[1])", -3 * xs + 3 * u);  // (-a[2]*x_scaled + a_end*u)/a[1]
  h.set("y", (4 - 2 * 3) * xs / 3 + 2 * u);    // ((bb[2] - d*a[2])*x_scaled)/a_end + d*u
  h.set("x[1]", xs / 3);                       // x = x_scaled/a_end
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-15);
  h.set("y", 1.7);
  EXPECT_NEAR(h.max_residual(), 0.1, 1e-12);
}

TEST(TransferFunction, ASecondOrderChainsItsStates) {
  // 100/(s^2 + 4*s + 100): bb = {0, 0, 100}, d = 0, a_end = 100.
  ComponentHarness h("Blocks.Continuous.TransferFunction", coefficients({100}, {1, 4, 100}));
  EXPECT_EQ(h.equations().size(), 5u);  // two derivatives, y, x[1], x[2]
  const double u = 1.0, x1 = 0.3, x2 = -0.2;
  h.set("u", u);
  h.set("x_scaled[1]", x1);
  h.set("x_scaled[2]", x2);
  h.set("der(x_scaled[1])", -(4 * x1 + 100 * x2) + 100 * u);
  h.set("der(x_scaled[2])", x1);
  h.set("y", 100 * x2 / 100);
  h.set("x[1]", x1 / 100);
  h.set("x[2]", x2 / 100);
  EXPECT_NEAR(h.max_residual(), 0.0, 1e-13);
}

TEST(TransferFunction, RejectsImproperAndMisSizedParameters) {
  EXPECT_THROW(
      ComponentHarness("Blocks.Continuous.TransferFunction", coefficients({1, 2, 3}, {1, 2})),
      ModelError);
  EXPECT_THROW(ComponentHarness("Blocks.Continuous.TransferFunction", coefficients({1}, {0, 1})),
               ModelError);
  EXPECT_THROW(ComponentHarness("Blocks.Continuous.TransferFunction",
                                [](model::Component& c) {
                                  coefficients({1}, {1, 3, 2})(c);
                                  c.find_array("x_start")->assign_vector({symbolic::Expr(1.0)});
                                }),
               ModelError);
}

TEST(TransferFunctionExample, StepResponsesMatchTheAnalyticOnes) {
  e2e::CsvTable t = simulate_netlist("examples/blocks/transfer_function.yaml");
  ASSERT_EQ(t.row_count(), 2001u);
  const double t0 = 0.1, T = 0.2, w = 10, D = 0.2, root = std::sqrt(1 - D * D), wd = w * root;
  std::size_t peak = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double s = t.time(r) - t0;
    if (s < -1e-12) {
      ASSERT_EQ(t.value(r, "lag.y"), 0.0);
      ASSERT_EQ(t.value(r, "resonant.y"), 0.0);
      ASSERT_EQ(t.value(r, "lead.y"), 0.0);
      continue;
    }
    // First order b = {1}, a = {T, 1}: 1 - exp(-s/T).
    ASSERT_NEAR(t.value(r, "lag.y"), 1 - std::exp(-s / T), 1e-6) << "t = " << t.time(r);
    // Second order b = {w^2}, a = {1, 2*D*w, w^2}.
    const double second = 1 - std::exp(-D * w * s) * std::sin(wd * s + std::acos(D)) / root;
    ASSERT_NEAR(t.value(r, "resonant.y"), second, 1e-5) << "t = " << t.time(r);
    // The unscaled states: y = w^2*x[2], x[1] = der(x[2]).
    ASSERT_NEAR(t.value(r, "resonant.x[2]"), t.value(r, "resonant.y") / (w * w), 1e-12);
    const double dy = std::exp(-D * w * s) * w * std::sin(wd * s) / root;  // d(second)/ds
    ASSERT_NEAR(t.value(r, "resonant.x[1]"), dy / (w * w), 1e-6) << "t = " << t.time(r);
    // (2*s + 4)/(s + 3): the direct feed-through jumps to 2, then 4/3 + 2/3*exp(-3*s).
    if (s > 1e-9)
      ASSERT_NEAR(t.value(r, "lead.y"), 4.0 / 3 + 2.0 / 3 * std::exp(-3 * s), 1e-6) << t.time(r);
    if (t.value(r, "resonant.y") > t.value(peak, "resonant.y")) peak = r;
  }
  EXPECT_NEAR(t.value(peak, "resonant.y"), 1 + std::exp(-pi * D / root), 1e-5);  // 1.52662
  EXPECT_NEAR(t.time(peak) - t0, pi / wd, 1e-3);
}

TEST(TransferFunctionInit, EachInitTypeStartsTheStatesAsMSL) {
  e2e::CsvTable t =
      simulate_netlist("tests/components/blocks/netlists/transfer_function_init.yaml");
  ASSERT_EQ(t.row_count(), 301u);
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double time = t.time(r);
    // SteadyState with a constant input: y = H(0)*u = 1/4*2 from t = 0 on.
    ASSERT_NEAR(t.value(r, "steady.y"), 0.5, 1e-9) << time;
    ASSERT_NEAR(t.value(r, "output.y"), 1 - 1.5 * std::exp(-time) + 0.75 * std::exp(-2 * time),
                1e-6)
        << time;
    ASSERT_NEAR(t.value(r, "state.y"), 1 - 1.3 * std::exp(-time) + 0.4 * std::exp(-2 * time), 1e-6)
        << time;
    ASSERT_NEAR(t.value(r, "state.x[2]"), t.value(r, "state.y"), 1e-12) << time;
    // nx = 0: y = d*u with d = b[1]/a[1].
    ASSERT_NEAR(t.value(r, "static.y"), 1.5 * std::sin(2 * pi * time), 1e-9) << time;
    // a = {1, 0}: an integrator, scaled with a_end = 1.
    ASSERT_NEAR(t.value(r, "integ.y"), 2 * time, 1e-7) << time;
  }
  EXPECT_NEAR(t.value(0, "output.y"), 0.25, 1e-12);
  EXPECT_NEAR(t.value(0, "state.x[1]"), 0.5, 1e-12);
  EXPECT_NEAR(t.value(0, "state.x[2]"), 0.1, 1e-12);
}

}  // namespace
}  // namespace causeway::components::testing
