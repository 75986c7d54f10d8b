#pragma once
// Blocks.Math.Max: pass through the largest signal (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   equations   y = max(u1, u2)
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Max : public domains::blocks::SI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == max(u1, u2)); }
};

}  // namespace causeway::components::blocks
