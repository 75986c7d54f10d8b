#include "tests/e2e/simulation_run.hpp"

namespace causeway::e2e {

SimulationRun simulate(const std::string& netlist_relative,
                       const std::vector<std::string>& extra_args) {
  SimulationRun run;
  const auto dir = fresh_temp_dir();
  run.result_file = dir / "result.csv";
  std::vector<std::string> args = {"simulate", source_path(netlist_relative), "-o",
                                   run.result_file.string(), "-q"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  run.cli = run_causeway(args, dir);
  if (std::filesystem::exists(run.result_file)) run.table = CsvTable::read(run.result_file);
  return run;
}

}  // namespace causeway::e2e
