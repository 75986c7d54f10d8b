#include "tests/e2e/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace causeway::e2e {
namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
  CsvTable table;
  std::ifstream in(path);
  if (!in) {
    ADD_FAILURE() << "cannot open result file " << path;
    return table;
  }
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "empty result file " << path;
    return table;
  }
  table.names_ = split_commas(line);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> row;
    for (const auto& field : split_commas(line)) {
      char* end = nullptr;
      double value = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0') {
        ADD_FAILURE() << path << ":" << line_number << ": not a number: '" << field << "'";
        return CsvTable{};
      }
      row.push_back(value);
    }
    if (row.size() != table.names_.size()) {
      ADD_FAILURE() << path << ":" << line_number << ": " << row.size() << " fields, header has "
                    << table.names_.size();
      return CsvTable{};
    }
    table.rows_.push_back(std::move(row));
  }
  return table;
}

size_t CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  ADD_FAILURE() << "no column '" << name << "' in the result";
  return 0;
}

double CsvTable::average(const std::string& name, double from, double to) const {
  const size_t k = column(name);
  double integral = 0.0;
  for (size_t r = 1; r < rows_.size(); ++r) {
    const double t0 = time(r - 1), t1 = time(r);
    if (t0 < from - 1e-12 || t1 > to + 1e-12) continue;
    integral += 0.5 * (rows_[r - 1][k] + rows_[r][k]) * (t1 - t0);
  }
  return integral / (to - from);
}

size_t CsvTable::row_at(double t) const {
  size_t best = 0;
  for (size_t i = 1; i < rows_.size(); ++i)
    if (std::abs(rows_[i][0] - t) < std::abs(rows_[best][0] - t)) best = i;
  return best;
}

}  // namespace causeway::e2e
