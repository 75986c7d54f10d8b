#include "components/Blocks/Math/Add.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Add, "Blocks.Math.Add", "Output the sum of the two inputs: y = k1*u1 + k2*u2");

}  // namespace causeway::components::blocks
