#include "components/Blocks/Sources/SampleTrigger.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(SampleTrigger, "Blocks.Sources.SampleTrigger",
                   "Generate sample trigger signal: true only at startTime + k*period");

}  // namespace causeway::components::blocks
