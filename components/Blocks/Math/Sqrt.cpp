#include "components/Blocks/Math/Sqrt.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Sqrt, "Blocks.Math.Sqrt", "Output the square root of the input: y = sqrt(u)");

}  // namespace causeway::components::blocks
