#include "components/Blocks/Logical/Not.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Not, "Blocks.Logical.Not", "Logical 'not': y = not u");

}  // namespace causeway::components::blocks
