#pragma once
// The friction and clutch tests' runs: a netlist simulated with event rows,
// and the instants at which a discrete column (a friction mode) switches.
#include <cstddef>
#include <string>
#include <vector>

#include "core/instantiate/instance.hpp"
#include "tests/e2e/csv_table.hpp"

namespace causeway::components::testing {

struct EventRun {
  e2e::CsvTable table;
  long events = 0;
};

// Simulates CAUSEWAY_SOURCE_DIR/`relative_path` with event rows.
EventRun simulate_path(const std::string& relative_path,
                       const std::vector<instantiate::ParameterOverride>& overrides = {});

// A netlist of tests/components/mechanics/netlists by its stem.
EventRun simulate(const std::string& name, const std::vector<instantiate::ParameterOverride>& overrides = {});

// The first event instant (a pair of rows at one time) where `column` changes
// from `from` to `to`; NaN when there is none. Returns the row after the event in `row`.
double switch_time(const e2e::CsvTable& table, const std::string& column, double from, double to,
                   std::size_t* row = nullptr);

}  // namespace causeway::components::testing
