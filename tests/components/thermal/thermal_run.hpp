#pragma once
// Runs a netlist of the source tree through pipeline::build_model and
// pipeline::simulate into a temporary CSV and reads the result back, for the
// end-to-end physics tests of the thermal components.
#include <string>
#include <vector>

namespace causeway::components::testing {

class ResultTable {
 public:
  const std::vector<std::string>& names() const { return names_; }
  std::size_t row_count() const { return rows_.size(); }
  double time(std::size_t row) const { return rows_[row][0]; }
  // The value of column `name` in row `row`; throws std::out_of_range for an unknown name.
  double value(std::size_t row, const std::string& name) const;
  // Trapezoidal integral of column `name` over all rows.
  double integral(const std::string& name) const;

  static ResultTable read(const std::string& csv_path);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

// Simulates CAUSEWAY_SOURCE_DIR/`netlist` (a path relative to the source
// tree) and returns its result table.
ResultTable simulate_netlist(const std::string& netlist);

}  // namespace causeway::components::testing
