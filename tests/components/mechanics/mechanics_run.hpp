#pragma once
// Mechanics netlists through the shared netlist runner (netlist_run.hpp).
#include <string>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

inline e2e::CsvTable simulate_netlist(const std::string& netlist) { return run_netlist(netlist).table; }

}  // namespace causeway::components::testing
