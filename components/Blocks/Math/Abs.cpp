#include "components/Blocks/Math/Abs.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Abs, "Blocks.Math.Abs", "Output the absolute value of the input: y = |u|");

}  // namespace causeway::components::blocks
