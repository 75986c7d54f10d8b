#include "components/Blocks/Logical/And.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(And, "Blocks.Logical.And", "Logical 'and': y = u1 and u2");

}  // namespace causeway::components::blocks
