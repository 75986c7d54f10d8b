#include "components/Blocks/Logical/GreaterThreshold.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(GreaterThreshold, "Blocks.Logical.GreaterThreshold", "Output y is true, if input u is greater than threshold");

}  // namespace causeway::components::blocks
