#include "tests/components/netlist_run.hpp"

#include <unistd.h>

#include <filesystem>

namespace causeway::components::testing {

NetlistRun run_netlist(const std::string& relative_path, bool event_rows,
                       const std::vector<instantiate::ParameterOverride>& overrides) {
  namespace fs = std::filesystem;
  const fs::path netlist = fs::path(CAUSEWAY_SOURCE_DIR) / relative_path;
  // One file per process and netlist: ctest runs test binaries in parallel.
  const fs::path result = fs::temp_directory_path() / ("causeway_component_" + netlist.stem().string() + "_" +
                                                       std::to_string(::getpid()) + ".csv");
  return run_netlist_file(netlist, result, event_rows, overrides);
}

NetlistRun run_netlist_file(const std::filesystem::path& netlist, const std::filesystem::path& result,
                            bool event_rows, const std::vector<instantiate::ParameterOverride>& overrides) {
  pipeline::BuiltModel model = pipeline::build_model(netlist.string(), overrides);
  pipeline::SimulationOptions options;
  options.output_file = result.string();
  options.progress = false;
  options.event_rows = event_rows;
  const pipeline::SimulationResult run = pipeline::simulate(model, options);
  NetlistRun out{e2e::CsvTable::read(result), run};
  std::filesystem::remove(result);
  return out;
}

}  // namespace causeway::components::testing
