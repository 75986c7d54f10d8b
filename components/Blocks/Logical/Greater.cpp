#include "components/Blocks/Logical/Greater.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Greater, "Blocks.Logical.Greater", "Output y is true, if input u1 is greater than input u2");

}  // namespace causeway::components::blocks
