#include "tests/components/mechanics/mechanics_run.hpp"

#include <unistd.h>

#include <filesystem>

#include "core/pipeline/pipeline.hpp"

namespace causeway::components::testing {

e2e::CsvTable simulate_netlist(const std::string& netlist) {
  std::string source = std::string(CAUSEWAY_SOURCE_DIR) + "/" + netlist;
  std::string stem = std::filesystem::path(netlist).stem().string();
  std::filesystem::path output =
      std::filesystem::temp_directory_path() /
      ("causeway_mechanics_" + stem + "_" + std::to_string(::getpid()) + ".csv");
  pipeline::BuiltModel model = pipeline::build_model(source, {});
  pipeline::SimulationOptions options;
  options.output_file = output.string();
  options.progress = false;
  pipeline::simulate(model, options);
  e2e::CsvTable table = e2e::CsvTable::read(output);
  std::filesystem::remove(output);
  return table;
}

}  // namespace causeway::components::testing
