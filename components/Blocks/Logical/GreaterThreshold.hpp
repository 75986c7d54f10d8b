#pragma once
// Blocks.Logical.GreaterThreshold: Output y is true, if input u is greater than threshold (MSL 4.0).
//   connectors  u (RealInput), y (BooleanOutput)
//   parameters  threshold = 0   comparison with respect to threshold
//   equations   y = u > threshold   (a state event where u = threshold)
#include "components/Blocks/Logical/partial_blocks.hpp"

namespace causeway::components::blocks {

class GreaterThreshold : public ThresholdComparison {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == greater(u, threshold)); }
};

}  // namespace causeway::components::blocks
