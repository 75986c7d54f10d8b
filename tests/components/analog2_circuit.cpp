#include "tests/components/analog2_circuit.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace causeway::components::testing {

AnalogRun run_circuit(const std::string& name, const std::string& netlist, bool event_rows) {
  namespace fs = std::filesystem;
  // One pair of files per process and circuit: ctest runs test binaries in parallel.
  const std::string stem = "causeway_analog_" + name + "_" + std::to_string(::getpid());
  const fs::path file = fs::temp_directory_path() / (stem + ".yaml");
  std::ofstream(file) << netlist;
  AnalogRun out = run_netlist_file(file, fs::temp_directory_path() / (stem + ".csv"), event_rows);
  fs::remove(file);
  return out;
}

std::string coupled_rl_transformer(const std::string& stop_time, const std::string& outputs) {
  return R"(
model: TransformerCoupledRL
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  E: {type: StepVoltage, V: 1}
  R1: {type: Resistor, R: 1}
  T: {type: Transformer, L1: 10 mH, L2: 40 mH, M: 16 mH}
  R2: {type: Resistor, R: 4}
  G: {type: Ground}
connections:
  - [E.p, R1.p]
  - [R1.n, T.p1]
  - [T.n1, E.n, G.p, T.n2, R2.n]
  - [T.p2, R2.p]
initial:
  - T.i1 = 0
  - T.i2 = 0
)" "experiment: {startTime: 0, stopTime: " +
         stop_time + ", interval: 0.25 ms, tolerance: 1e-10}\noutputs: " + outputs + "\n";
}

}  // namespace causeway::components::testing
