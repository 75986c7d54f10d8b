#include "tests/components/blocks/simulation.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace causeway::components::testing {

SimulationRun run_netlist(const std::string& relative_path, bool event_rows) {
  namespace fs = std::filesystem;
  const fs::path netlist = fs::path(CAUSEWAY_SOURCE_DIR) / relative_path;
  const fs::path result =
      fs::temp_directory_path() /
      ("causeway_blocks_" + netlist.stem().string() + "_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".csv");
  pipeline::BuiltModel model = pipeline::build_model(netlist.string(), {});
  pipeline::SimulationOptions options;
  options.output_file = result.string();
  options.progress = false;
  options.event_rows = event_rows;
  const pipeline::SimulationResult run = pipeline::simulate(model, options);
  SimulationRun out{e2e::CsvTable::read(result), run};
  fs::remove(result);
  return out;
}

}  // namespace causeway::components::testing
