// Registers the signal connectors and partial blocks under Blocks.Interfaces.
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/blocks/SI2SO.hpp"
#include "domains/blocks/SISO.hpp"
#include "domains/blocks/SignalSource.hpp"

namespace causeway::domains::blocks {

CAUSEWAY_COMPONENT(RealInput, "Blocks.Interfaces.RealInput", "Real input signal connector");
CAUSEWAY_COMPONENT(RealOutput, "Blocks.Interfaces.RealOutput", "Real output signal connector");
CAUSEWAY_PARTIAL(SO, "Blocks.Interfaces.SO", "Block with one real output y");
CAUSEWAY_PARTIAL(SISO, "Blocks.Interfaces.SISO", "Block with one real input u and one real output y");
CAUSEWAY_PARTIAL(SI2SO, "Blocks.Interfaces.SI2SO",
                 "Block with two real inputs u1, u2 and one real output y");
CAUSEWAY_PARTIAL(SignalSource, "Blocks.Interfaces.SignalSource",
                 "Signal source with an offset and a start time");

}  // namespace causeway::domains::blocks
