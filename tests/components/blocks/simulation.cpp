#include "tests/components/blocks/simulation.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/pipeline/pipeline.hpp"

namespace causeway::components::testing {

e2e::CsvTable simulate_netlist(const std::string& relative_path) {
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
  pipeline::simulate(model, options);
  e2e::CsvTable table = e2e::CsvTable::read(result);
  fs::remove(result);
  return table;
}

}  // namespace causeway::components::testing
