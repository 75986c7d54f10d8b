#include "components/Blocks/Math/BooleanToReal.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(BooleanToReal, "Blocks.Math.BooleanToReal",
                   "Convert Boolean to Real signal: y = if u then realTrue else realFalse");

}  // namespace causeway::components::blocks
