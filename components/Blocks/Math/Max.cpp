#include "components/Blocks/Math/Max.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Max, "Blocks.Math.Max", "Pass through the largest signal: y = max(u1, u2)");

}  // namespace causeway::components::blocks
