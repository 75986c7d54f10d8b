#pragma once
// A small circuit written in the test itself (a netlist as a string), run
// through the pipeline (build_model + simulate) into a temporary CSV and read
// back: the analog component tests state the circuit next to the numbers
// they assert.
#include <string>

#include "tests/components/netlist_run.hpp"

namespace causeway::components::testing {

using AnalogRun = NetlistRun;

// `name` names the temporary files (unique per process); `event_rows`: the
// rows just before and after each event as well (--event-rows).
AnalogRun run_circuit(const std::string& name, const std::string& netlist, bool event_rows = false);

// The coupled RL circuit of the Transformer tests: a 1 V step through
// R1 = 1 Ohm into the primary (L1 = 10 mH), the secondary (L2 = 40 mH,
// M = 16 mH) loaded by R2 = 4 Ohm, both currents 0 at the start; up to
// `stop_time` every 0.25 ms at tolerance 1e-10, writing `outputs` (a YAML list).
std::string coupled_rl_transformer(const std::string& stop_time, const std::string& outputs);

}  // namespace causeway::components::testing
