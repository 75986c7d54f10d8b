#include "components/Blocks/Logical/Less.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Less, "Blocks.Logical.Less", "Output y is true, if input u1 is less than input u2");

}  // namespace causeway::components::blocks
