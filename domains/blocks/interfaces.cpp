// Registers the signal connectors and partial blocks under Blocks.Interfaces.
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::domains::blocks {

CAUSEWAY_COMPONENT(RealInput, "Blocks.Interfaces.RealInput", "Real input signal connector");
CAUSEWAY_COMPONENT(RealOutput, "Blocks.Interfaces.RealOutput", "Real output signal connector");
CAUSEWAY_PARTIAL(SO, "Blocks.Interfaces.SO", "Block with one real output y");
CAUSEWAY_PARTIAL(SISO, "Blocks.Interfaces.SISO", "Block with one real input u and one real output y");

}  // namespace causeway::domains::blocks
