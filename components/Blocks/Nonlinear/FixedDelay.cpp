#include "components/Blocks/Nonlinear/FixedDelay.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(FixedDelay, "Blocks.Nonlinear.FixedDelay",
                   "Delay block with fixed delay time: y = delay(u, delayTime)");

}  // namespace causeway::components::blocks
