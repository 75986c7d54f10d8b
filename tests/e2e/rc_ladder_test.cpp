// End-to-end: examples/electrical/rc_ladder.yaml (N = 10 and --set N=3)
// against an independent RK4 solution of the ladder's linear ODE.
#include <gtest/gtest.h>

#include <string>

#include "tests/e2e/reference_solutions.hpp"
#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {
namespace {

constexpr double kCellRc = 1.0 * 1e-3;  // R = 1 Ohm, C = 1 mF per cell
const std::vector<double> kCheckTimes = {0.001, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5};

std::string cell_voltage(int k) { return "cell[" + std::to_string(k) + "].C1.v"; }

void expect_ladder_matches_reference(const CsvTable& table, int cells) {
  std::vector<std::string> expected_names = {"time"};
  for (int k = 1; k <= cells; ++k) expected_names.push_back(cell_voltage(k));
  ASSERT_EQ(table.names(), expected_names);  // cell[*].C1.v expands in index order
  ASSERT_EQ(table.row_count(), 1001u);       // 0 .. 0.5 s every 0.5 ms
  EXPECT_EQ(table.time(1000), 0.5);
  auto reference = rc_ladder_voltages(cells, kCellRc, 1.0, kCheckTimes, 1e-6);
  for (size_t i = 0; i < kCheckTimes.size(); ++i)
    for (int k = 1; k <= cells; ++k)
      EXPECT_NEAR(table.value_at(kCheckTimes[i], cell_voltage(k)), reference[i][k - 1], 2e-5)
          << cell_voltage(k) << " at t = " << kCheckTimes[i];
}

TEST(RcLadderExample, TenCellsMatchAnIndependentRk4Solution) {
  auto run = simulate("examples/electrical/rc_ladder.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  expect_ladder_matches_reference(run.table, 10);
  // The netlist's table, and its claim that every voltage is within 2e-5 V of 1 V at 0.5 s.
  EXPECT_NEAR(run.table.value_at(0.01, "cell[1].C1.v"), 0.822726, 2e-5);
  EXPECT_NEAR(run.table.value_at(0.05, "cell[5].C1.v"), 0.717074, 2e-5);
  EXPECT_NEAR(run.table.value_at(0.1, "cell[10].C1.v"), 0.864250, 2e-5);
  for (int k = 1; k <= 10; ++k) EXPECT_NEAR(run.table.value_at(0.5, cell_voltage(k)), 1.0, 2e-5);
}

TEST(RcLadderExample, VoltagesRiseMonotonicallyNearerCellsFirst) {
  auto run = simulate("examples/electrical/rc_ladder.yaml");
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  const auto& table = run.table;
  ASSERT_EQ(table.row_count(), 1001u);
  for (size_t row = 1; row < table.row_count(); ++row) {
    for (int k = 1; k <= 10; ++k) {
      ASSERT_GE(table.value(row, cell_voltage(k)), table.value(row - 1, cell_voltage(k)) - 1e-9);
      if (k > 1) {
        ASSERT_GE(table.value(row, cell_voltage(k - 1)), table.value(row, cell_voltage(k)) - 1e-9);
      }
    }
  }
}

TEST(RcLadderExample, SetNumberOfCellsToThree) {
  auto run = simulate("examples/electrical/rc_ladder.yaml", {"--set", "N=3"});
  ASSERT_EQ(run.cli.exit_status, 0) << run.cli.err;
  expect_ladder_matches_reference(run.table, 3);
}

}  // namespace
}  // namespace causeway::e2e
