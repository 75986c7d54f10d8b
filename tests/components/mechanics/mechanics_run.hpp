#pragma once
// Runs a netlist of the source tree through pipeline::build_model and
// pipeline::simulate into a temporary CSV and reads the result back, for the
// end-to-end physics tests of the mechanical components.
#include <string>

#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

// Simulates CAUSEWAY_SOURCE_DIR/`netlist` (a path relative to the source tree).
e2e::CsvTable simulate_netlist(const std::string& netlist);

}  // namespace causeway::components::testing
