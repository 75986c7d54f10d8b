#include "components/Blocks/Logical/LessThreshold.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(LessThreshold, "Blocks.Logical.LessThreshold", "Output y is true, if input u is less than threshold");

}  // namespace causeway::components::blocks
