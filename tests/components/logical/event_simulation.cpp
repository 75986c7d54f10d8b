#include "tests/components/logical/event_simulation.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/pipeline/pipeline.hpp"

namespace causeway::components::testing {

EventRun simulate_with_event_rows(const std::string& relative_path) {
  namespace fs = std::filesystem;
  const fs::path netlist = fs::path(CAUSEWAY_SOURCE_DIR) / relative_path;
  const fs::path result =
      fs::temp_directory_path() /
      ("causeway_logical_" + netlist.stem().string() + "_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".csv");
  pipeline::BuiltModel model = pipeline::build_model(netlist.string(), {});
  pipeline::SimulationOptions options;
  options.output_file = result.string();
  options.progress = false;
  options.event_rows = true;
  pipeline::SimulationResult outcome = pipeline::simulate(model, options);
  EventRun run{e2e::CsvTable::read(result), static_cast<int>(outcome.events)};
  fs::remove(result);
  return run;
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
