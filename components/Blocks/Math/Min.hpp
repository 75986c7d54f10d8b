#pragma once
// Blocks.Math.Min: pass through the smallest signal (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   equations   y = min(u1, u2)
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Min : public domains::blocks::SI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == min(u1, u2)); }
};

}  // namespace causeway::components::blocks
