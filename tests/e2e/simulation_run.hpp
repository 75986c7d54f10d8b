#pragma once
// One `causeway simulate` of a netlist from the source tree into a fresh temp
// folder, with its result CSV read back: the building block of the example tests.
#include <filesystem>
#include <string>
#include <vector>

#include "tests/e2e/cli_runner.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::e2e {

struct SimulationRun {
  CliResult cli;
  std::filesystem::path result_file;
  CsvTable table;  // empty unless the result file exists
};

// `causeway simulate <source dir>/NETLIST -o <temp>/result.csv -q EXTRA...`.
SimulationRun simulate(const std::string& netlist_relative,
                       const std::vector<std::string>& extra_args = {});

}  // namespace causeway::e2e
