#pragma once
// One netlist of the source tree run through the pipeline (build_model +
// simulate) into a temporary CSV, read back: what every component test that
// simulates a circuit or a mechanism starts from.
#include <filesystem>
#include <string>
#include <vector>

#include "core/pipeline/pipeline.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

struct NetlistRun {
  e2e::CsvTable table;
  pipeline::SimulationResult result;  // events, steps, zero-crossing functions, ...
};

// `relative_path` from the source root ("examples/blocks/pi_loop.yaml");
// `event_rows`: the rows just before and after each event as well
// (--event-rows); `overrides`: --set NAME=VALUE.
NetlistRun run_netlist(const std::string& relative_path, bool event_rows = false,
                       const std::vector<instantiate::ParameterOverride>& overrides = {});

// The same for a netlist anywhere: `result` is the temporary CSV to write
// (removed after reading).
NetlistRun run_netlist_file(const std::filesystem::path& netlist, const std::filesystem::path& result,
                            bool event_rows = false,
                            const std::vector<instantiate::ParameterOverride>& overrides = {});

}  // namespace causeway::components::testing
