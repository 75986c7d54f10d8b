#include "components/Blocks/Math/Feedback.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Feedback, "Blocks.Math.Feedback",
                   "Output the difference between commanded and feedback input: y = u1 - u2");

}  // namespace causeway::components::blocks
