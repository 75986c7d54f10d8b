#include "components/Blocks/Math/Add3.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Add3, "Blocks.Math.Add3",
                   "Output the sum of the three inputs: y = k1*u1 + k2*u2 + k3*u3");

}  // namespace causeway::components::blocks
