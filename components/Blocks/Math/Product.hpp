#pragma once
// Blocks.Math.Product: output the product of the two inputs (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   equations   y = u1*u2
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Product : public domains::blocks::SI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == u1 * u2); }
};

}  // namespace causeway::components::blocks
