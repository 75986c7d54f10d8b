#include "components/Blocks/Math/Min.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Min, "Blocks.Math.Min", "Pass through the smallest signal: y = min(u1, u2)");

}  // namespace causeway::components::blocks
