// Registers the discrete signal connectors under Blocks.Interfaces.
#include "core/model/registry.hpp"
#include "domains/blocks/BooleanSignal.hpp"

namespace causeway::domains::blocks {

CAUSEWAY_COMPONENT(BooleanInput, "Blocks.Interfaces.BooleanInput", "Boolean input signal connector");
CAUSEWAY_COMPONENT(BooleanOutput, "Blocks.Interfaces.BooleanOutput", "Boolean output signal connector");
CAUSEWAY_COMPONENT(IntegerInput, "Blocks.Interfaces.IntegerInput", "Integer input signal connector");
CAUSEWAY_COMPONENT(IntegerOutput, "Blocks.Interfaces.IntegerOutput", "Integer output signal connector");

}  // namespace causeway::domains::blocks
