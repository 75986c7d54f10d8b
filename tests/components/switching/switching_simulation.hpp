#pragma once
// Switching circuits through the shared netlist runner (netlist_run.hpp),
// with the number of events.
#include <string>
#include <utility>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

struct SwitchingRun {
  e2e::CsvTable table;
  long events = 0;
};

inline SwitchingRun simulate_switching(const std::string& relative_path, bool event_rows = false) {
  NetlistRun run = run_netlist(relative_path, event_rows);
  return {std::move(run.table), static_cast<long>(run.result.events)};
}

}  // namespace causeway::components::testing
