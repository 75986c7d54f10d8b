#pragma once
// Blocks.Sources.BooleanConstant: generate constant signal of type Boolean (MSL 4.0).
//   connectors  y (BooleanOutput)
//   parameters  k = true   constant output value
//   equations   y = k
#include "components/Blocks/Sources/boolean_source.hpp"

namespace causeway::components::blocks {

class BooleanConstant : public BooleanSource {
 public:
  BooleanConstant() { k = boolean_parameter("k", true, "Constant output value"); }
  void equations(model::Equations& eq) const override { eq.add(y == k); }

 private:
  model::Expr k;
};

}  // namespace causeway::components::blocks
