#include "components/Blocks/Math/Product.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

CAUSEWAY_COMPONENT(Product, "Blocks.Math.Product",
                   "Output the product of the two inputs: y = u1*u2");

}  // namespace causeway::components::blocks
