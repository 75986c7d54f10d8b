#include "components/Blocks/Sources/Constant.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Constant, "Blocks.Sources.Constant", "Generate a constant signal: y = k");

}  // namespace causeway::components::blocks
