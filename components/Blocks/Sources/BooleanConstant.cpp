#include "components/Blocks/Sources/BooleanConstant.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(BooleanConstant, "Blocks.Sources.BooleanConstant",
                   "Generate constant signal of type Boolean: y = k");

}  // namespace causeway::components::blocks
