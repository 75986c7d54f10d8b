#include "tests/components/thermal/thermal_run.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/pipeline/pipeline.hpp"

namespace causeway::components::testing {

double ResultTable::value(std::size_t row, const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return rows_.at(row).at(k);
  throw std::out_of_range("no column " + name);
}

double ResultTable::integral(const std::string& name) const {
  double sum = 0.0;
  for (std::size_t k = 1; k < rows_.size(); ++k)
    sum += 0.5 * (time(k) - time(k - 1)) * (value(k, name) + value(k - 1, name));
  return sum;
}

ResultTable ResultTable::read(const std::string& csv_path) {
  ResultTable table;
  std::ifstream in(csv_path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty result " + csv_path);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) table.names_.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    table.rows_.push_back(std::move(values));
  }
  return table;
}

ResultTable simulate_netlist(const std::string& netlist) {
  std::string source = std::string(CAUSEWAY_SOURCE_DIR) + "/" + netlist;
  std::string stem = std::filesystem::path(netlist).stem().string();
  std::filesystem::path output =
      std::filesystem::temp_directory_path() /
      ("causeway_thermal_" + stem + "_" + std::to_string(::getpid()) + ".csv");
  pipeline::BuiltModel model = pipeline::build_model(source, {});
  pipeline::SimulationOptions options;
  options.output_file = output.string();
  options.progress = false;
  pipeline::simulate(model, options);
  ResultTable table = ResultTable::read(output.string());
  std::filesystem::remove(output);
  return table;
}

}  // namespace causeway::components::testing
