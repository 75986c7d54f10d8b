#include "tests/components/analog2_circuit.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace causeway::components::testing {

AnalogRun run_circuit(const std::string& name, const std::string& netlist, bool event_rows) {
  namespace fs = std::filesystem;
  // One pair of files per process and circuit: ctest runs test binaries in parallel.
  const std::string stem = "causeway_analog_" + name + "_" + std::to_string(::getpid());
  const fs::path file = fs::temp_directory_path() / (stem + ".yaml");
  std::ofstream(file) << netlist;
  AnalogRun out = run_netlist_file(file, fs::temp_directory_path() / (stem + ".csv"), event_rows);
  fs::remove(file);
  return out;
}

}  // namespace causeway::components::testing
