#pragma once
// Thermal netlists through the shared netlist runner (netlist_run.hpp), and
// the time integral of a result column (energy from power).
#include <string>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

using ResultTable = e2e::CsvTable;

inline ResultTable simulate_netlist(const std::string& netlist) { return run_netlist(netlist).table; }

// Trapezoidal integral of column `name` over all rows.
inline double integral(const ResultTable& table, const std::string& name) {
  double sum = 0.0;
  for (std::size_t k = 1; k < table.row_count(); ++k)
    sum += 0.5 * (table.time(k) - table.time(k - 1)) * (table.value(k, name) + table.value(k - 1, name));
  return sum;
}

}  // namespace causeway::components::testing
