// End-to-end: examples/custom/extends_component.yaml (a netlist-defined
// component extending OnePort) and examples/blocks/gain_chain.yaml (signal
// blocks feeding a model-level equation), against their stated solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

TEST(ExtendsComponentExample, CubicResistorAndRcBranch) {
  auto run = simulate("examples/custom/extends_component.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  EXPECT_EQ(table.names(),
            (std::vector<std::string>{"time", "Rnl.v", "Rnl.i", "C.v", "R.i", "V.i"}));
  ASSERT_EQ(table.row_count(), 501u);  // 0 .. 5 ms every 10 us
  const double tau = 1e3 * 1e-6;
  for (size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k), decay = std::exp(-t / tau);
    // i + i^3 = 2 has the single real root i = 1.
    ASSERT_NEAR(table.value(k, "Rnl.i"), 1.0, 1e-8) << "t = " << t;
    ASSERT_NEAR(table.value(k, "Rnl.v"), 2.0, 1e-8) << "t = " << t;
    ASSERT_NEAR(table.value(k, "C.v"), 2 * (1 - decay), 2e-5) << "t = " << t;
    ASSERT_NEAR(table.value(k, "R.i"), 2e-3 * decay, 2e-8) << "t = " << t;
    ASSERT_NEAR(table.value(k, "V.i"), -(1 + 2e-3 * decay), 2e-8) << "t = " << t;
  }
  EXPECT_NEAR(table.value_at(1e-3, "C.v"), 1.2642411, 2e-5);
  EXPECT_NEAR(table.value_at(5e-3, "C.v"), 1.9865241, 2e-5);
}

TEST(GainChainExample, SineGainAndIntegral) {
  auto run = simulate("examples/blocks/gain_chain.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "s.y", "g.y", "z"}));
  ASSERT_EQ(table.row_count(), 201u);  // 0 .. 2 s every 10 ms
  const double w = 2 * std::numbers::pi;
  for (size_t k = 0; k < table.row_count(); ++k) {
    double t = table.time(k);
    ASSERT_NEAR(table.value(k, "s.y"), std::sin(w * t), 1e-9) << "t = " << t;
    ASSERT_NEAR(table.value(k, "g.y"), 2 * std::sin(w * t), 1e-9) << "t = " << t;
    ASSERT_NEAR(table.value(k, "z"), (1 - std::cos(w * t)) / std::numbers::pi, 1e-6) << "t = " << t;
  }
  EXPECT_NEAR(table.value_at(0.25, "z"), 0.31830989, 1e-6);
  EXPECT_NEAR(table.value_at(0.5, "z"), 0.63661977, 1e-6);
  EXPECT_NEAR(table.value_at(1.0, "z"), 0.0, 1e-6);
}

}  // namespace
}  // namespace causeway::e2e
