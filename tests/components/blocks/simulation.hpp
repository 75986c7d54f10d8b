#pragma once
// Runs a netlist of the source tree through the pipeline (build_model +
// simulate) into a temporary CSV and reads the result back.
#include <string>

#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

// `relative_path` from the source root, e.g. "examples/blocks/pi_loop.yaml".
e2e::CsvTable simulate_netlist(const std::string& relative_path);

}  // namespace causeway::components::testing
