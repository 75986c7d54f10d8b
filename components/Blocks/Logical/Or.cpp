#include "components/Blocks/Logical/Or.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Or, "Blocks.Logical.Or", "Logical 'or': y = u1 or u2");

}  // namespace causeway::components::blocks
