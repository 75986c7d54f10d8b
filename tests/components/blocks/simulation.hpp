#pragma once
// Runs a netlist of the source tree through the pipeline (build_model +
// simulate) into a temporary CSV and reads the result back.
#include <string>

#include "core/pipeline/pipeline.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

struct SimulationRun {
  e2e::CsvTable table;
  pipeline::SimulationResult result;  // events, zero-crossing functions, ...
};

// `relative_path` from the source root, e.g. "examples/blocks/pi_loop.yaml";
// `event_rows`: the rows just before and after each event as well (--event-rows).
SimulationRun run_netlist(const std::string& relative_path, bool event_rows = false);

inline e2e::CsvTable simulate_netlist(const std::string& relative_path, bool event_rows = false) {
  return run_netlist(relative_path, event_rows).table;
}

}  // namespace causeway::components::testing
