#pragma once
// Blocks.Math.Division: output the first input divided by the second input (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   equations   y = u1/u2
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Division : public domains::blocks::SI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == u1 / u2); }
};

}  // namespace causeway::components::blocks
