#pragma once
// The blocks tests' name for the shared netlist runner (netlist_run.hpp).
#include <string>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

using SimulationRun = NetlistRun;

inline e2e::CsvTable simulate_netlist(const std::string& relative_path, bool event_rows = false) {
  return run_netlist(relative_path, event_rows).table;
}

}  // namespace causeway::components::testing
