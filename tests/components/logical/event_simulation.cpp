#include "tests/components/logical/event_simulation.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

EventRun simulate_with_event_rows(const std::string& relative_path) {
  NetlistRun run = run_netlist(relative_path, /*event_rows=*/true);
  return {std::move(run.table), static_cast<int>(run.result.events)};
}

std::vector<double> switching_times(const e2e::CsvTable& table, const std::string& name) {
  std::vector<double> times;
  for (size_t r = 1; r < table.row_count(); ++r) {
    if (table.value(r, name) == table.value(r - 1, name)) continue;
    EXPECT_EQ(table.time(r), table.time(r - 1)) << name << " changes between rows, not at an event";
    times.push_back(table.time(r));
  }
  return times;
}

}  // namespace causeway::components::testing
