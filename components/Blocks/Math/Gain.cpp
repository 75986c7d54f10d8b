#include "components/Blocks/Math/Gain.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Gain, "Blocks.Math.Gain",
                   "Output the product of a gain value with the input signal: y = k*u");

}  // namespace causeway::components::blocks
