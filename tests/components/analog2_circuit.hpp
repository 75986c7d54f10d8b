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

}  // namespace causeway::components::testing
