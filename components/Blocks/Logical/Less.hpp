#pragma once
// Blocks.Logical.Less: Output y is true, if input u1 is less than input u2 (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (BooleanOutput)
//   equations   y = u1 < u2   (a state event where u1 = u2)
#include "components/Blocks/Logical/partial_blocks.hpp"

namespace causeway::components::blocks {

class Less : public RealComparison {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == less(u1, u2)); }
};

}  // namespace causeway::components::blocks
