// End-to-end: the options of `causeway simulate` (NETLIST.md section 3) change
// the result as the physics and the contract say, shown on rc_step.yaml.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

const char* const kRcStep = "examples/electrical/rc_step.yaml";

// C.v of rc_step 2 ms after the 1 ms step, for a time constant tau.
double voltage_two_ms_after_step(double tau) { return 10.0 * (1.0 - std::exp(-2e-3 / tau)); }

TEST(SimulateOptions, SetComponentParameterChangesTheTimeConstant) {
  // R.R overrides the netlist's binding R: R0, so tau = 2 kOhm * 1 uF = 2 ms.
  auto run = simulate(kRcStep, {"--set", "R.R=2 kOhm"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_NEAR(run.table.value_at(3e-3, "C.v"), voltage_two_ms_after_step(2e-3), 1e-4);  // 6.3212 V
  EXPECT_NEAR(run.table.value_at(3e-3, "R.i"), 10.0 / 2e3 * std::exp(-1.0), 1e-7);
}

TEST(SimulateOptions, SetAcceptsAQuantityWithoutSpace) {
  auto run = simulate(kRcStep, {"--set", "R.R=2kOhm"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_NEAR(run.table.value_at(3e-3, "C.v"), voltage_two_ms_after_step(2e-3), 1e-4);
}

TEST(SimulateOptions, SetTopLevelParameterPropagatesToComponents) {
  // R0 = 500 Ohm reaches R.R through its binding: tau = 0.5 ms.
  auto run = simulate(kRcStep, {"--set", "R0=500"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_NEAR(run.table.value_at(3e-3, "C.v"), voltage_two_ms_after_step(0.5e-3),
              1e-4);  // 9.8168 V
  EXPECT_NEAR(run.table.value_at(1.5e-3, "C.v"), 10.0 * (1.0 - std::exp(-1.0)), 1e-4);
}

TEST(SimulateOptions, SeveralSetsApplyTogether) {
  // tau = R0*C0 = 2 kOhm * 0.5 uF = 1 ms, as in the netlist: no change in C.v.
  auto run = simulate(kRcStep, {"--set", "R0=2000", "--set", "C0=5e-7"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_NEAR(run.table.value_at(3e-3, "C.v"), voltage_two_ms_after_step(1e-3), 1e-4);
  EXPECT_NEAR(run.table.value_at(1e-3, "R.i"), 10.0 / 2e3, 1e-7);  // the step current halves
}

TEST(SimulateOptions, SetTopLevelQuantityAsTheNetlistWritesIt) {
  // The netlist writes R0: {value: 1 kOhm} (no declared unit); --set must
  // accept the same form (NETLIST.md section 3: "numbers or quantity strings").
  auto run = simulate(kRcStep, {"--set", "R0=2 kOhm"});
  if (run.cli.exit_status != 0)
    ADD_FAILURE() << "--set R0=2 kOhm is rejected although the netlist gives R0 as '1 kOhm': "
                 << run.cli.err;
  EXPECT_NEAR(run.table.value_at(3e-3, "C.v"), voltage_two_ms_after_step(2e-3), 1e-4);
}

TEST(SimulateOptions, OutputPatternExpandsInDeclarationOrder) {
  auto run = simulate(kRcStep, {"--outputs", "C.*"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& names = run.table.names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "time");
  for (size_t i = 1; i < names.size(); ++i) EXPECT_EQ(names[i].rfind("C.", 0), 0u) << names[i];
  // The Capacitor declares v before i (OnePort), then its pins.
  EXPECT_EQ(names[1], "C.v");
  EXPECT_EQ(names[2], "C.i");
  EXPECT_NEAR(run.table.value_at(2e-3, "C.i"), 1e-6 * 10.0 / 1e-3 * std::exp(-1.0),
              1e-7);  // C*dv/dt
}

TEST(SimulateOptions, OutputListKeepsTheGivenOrder) {
  auto run = simulate(kRcStep, {"--outputs", "R.i,C.v"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  EXPECT_EQ(run.table.names(), (std::vector<std::string>{"time", "R.i", "C.v"}));
}

TEST(SimulateOptions, OutputPatternMatchingNothingIsAnError) {
  auto run = simulate(kRcStep, {"--outputs", "Q.*"});
  EXPECT_EQ(run.cli.exit_status, 1) << run.cli.err;
  EXPECT_NE(run.cli.err.find("Q.*"), std::string::npos) << run.cli.err;
}

TEST(SimulateOptions, StopTimeShortensTheRun) {
  auto run = simulate(kRcStep, {"--stop-time", "5ms"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  ASSERT_EQ(run.table.row_count(), 501u);
  EXPECT_EQ(run.table.time(500), 0.005);
  EXPECT_NEAR(run.table.value(500, "C.v"), 10.0 * (1.0 - std::exp(-4.0)), 1e-4);
}

TEST(SimulateOptions, IntervalSetsTheOutputGrid) {
  auto run = simulate(kRcStep, {"--interval", "1ms"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  ASSERT_EQ(run.table.row_count(), 11u);
  for (size_t k = 0; k < 11; ++k) EXPECT_NEAR(run.table.time(k), k * 1e-3, 1e-15);
  EXPECT_NEAR(run.table.value_at(5e-3, "C.v"), 10.0 * (1.0 - std::exp(-4.0)), 1e-4);
}

TEST(SimulateOptions, StopTimeAndIntervalTogether) {
  auto run = simulate(kRcStep, {"--stop-time", "5 ms", "--interval", "1 ms"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  ASSERT_EQ(run.table.row_count(), 6u);
  EXPECT_EQ(run.table.time(5), 0.005);
}

TEST(SimulateOptions, DefaultOutputIsModelNameInTheCurrentFolder) {
  const auto dir = fresh_temp_dir();
  auto cli = run_causeway({"simulate", source_path(kRcStep), "-q"}, dir);
  ASSERT_EQ(cli.exit_status, 0) << cli.err;
  const auto expected_file = dir / "RCStep.csv";  // model: RCStep
  ASSERT_TRUE(std::filesystem::exists(expected_file)) << "no " << expected_file;
  auto table = CsvTable::read(expected_file);
  EXPECT_EQ(table.row_count(), 1001u);
  EXPECT_EQ(table.names(), (std::vector<std::string>{"time", "C.v", "R.i"}));
}

}  // namespace
}  // namespace causeway::e2e
