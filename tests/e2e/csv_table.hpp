#pragma once
// A result CSV (NETLIST.md section 4) read into memory: the header names and
// the rows of numbers, with look-up by column name and by time.
#include <filesystem>
#include <string>
#include <vector>

namespace causeway::e2e {

class CsvTable {
 public:
  // Reads `path`; a missing file or a malformed number fails the current test
  // (ADD_FAILURE) and leaves the table empty.
  static CsvTable read(const std::filesystem::path& path);

  const std::vector<std::string>& names() const { return names_; }
  size_t row_count() const { return rows_.size(); }
  const std::vector<double>& row(size_t index) const { return rows_[index]; }

  // The column's index; fails the current test and returns 0 if it is absent.
  size_t column(const std::string& name) const;
  double value(size_t row_index, const std::string& name) const {
    return rows_[row_index][column(name)];
  }
  double time(size_t row_index) const { return rows_[row_index][0]; }

  // The time average of `name` over [from, to], by trapezoids over the rows
  // there (an average output over whole switching periods).
  double average(const std::string& name, double from, double to) const;

  // The index of the row whose time is nearest to `t`.
  size_t row_at(double t) const;
  // `name` at the row nearest to `t`; the caller picks grid times.
  double value_at(double t, const std::string& name) const { return value(row_at(t), name); }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace causeway::e2e
