#pragma once
// Blocks.Math.Sqrt: output the square root of the input (input >= 0 required) (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   equations   y = sqrt(u)
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Sqrt : public domains::blocks::SISO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == sqrt(u)); }
};

}  // namespace causeway::components::blocks
