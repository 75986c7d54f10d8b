#include "tests/components/mechanics/event_runs.hpp"

#include <cmath>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

EventRun simulate_path(const std::string& relative_path,
                       const std::vector<instantiate::ParameterOverride>& overrides) {
  NetlistRun run = run_netlist(relative_path, /*event_rows=*/true, overrides);
  return {std::move(run.table), static_cast<long>(run.result.events)};
}

EventRun simulate(const std::string& name, const std::vector<instantiate::ParameterOverride>& overrides) {
  return simulate_path("tests/components/mechanics/netlists/" + name + ".yaml", overrides);
}

double switch_time(const e2e::CsvTable& table, const std::string& column, double from, double to,
                   std::size_t* row) {
  for (std::size_t r = 1; r < table.row_count(); ++r)
    if (table.time(r) == table.time(r - 1) && table.value(r - 1, column) == from &&
        table.value(r, column) == to) {
      if (row) *row = r;
      return table.time(r);
    }
  return std::nan("");
}

}  // namespace causeway::components::testing
