#include "components/Blocks/Math/Division.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Division, "Blocks.Math.Division",
                   "Output the first input divided by the second: y = u1/u2");

}  // namespace causeway::components::blocks
