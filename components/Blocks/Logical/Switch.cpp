#include "components/Blocks/Logical/Switch.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Switch, "Blocks.Logical.Switch",
                   "Switch between two Real signals: y = if u2 then u1 else u3");

}  // namespace causeway::components::blocks
