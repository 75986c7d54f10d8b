#pragma once
// Runs a netlist of the source tree through the pipeline with a row just
// before and after each event, and reads where a signal switches.
#include <string>
#include <vector>

#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

struct EventRun {
  e2e::CsvTable table;
  int events = 0;
};

// `relative_path` from the source root, e.g. "examples/discrete/sampled_pi.yaml".
EventRun simulate_with_event_rows(const std::string& relative_path);

// The instants where column `name` changes value: the time of a pair of rows
// at one instant (before and after the event) whose values differ.
std::vector<double> switching_times(const e2e::CsvTable& table, const std::string& name);

}  // namespace causeway::components::testing
