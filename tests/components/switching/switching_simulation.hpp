#pragma once
// Runs a netlist of the source tree through the pipeline into a temporary
// CSV and reads it back, with the event count of the run.
#include <string>

#include "core/pipeline/pipeline.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

struct SwitchingRun {
  e2e::CsvTable table;
  long events = 0;
};

// `relative_path` from the source root, e.g. "examples/switching/buck_converter.yaml".
SwitchingRun simulate_switching(const std::string& relative_path, bool event_rows = false);

}  // namespace causeway::components::testing
