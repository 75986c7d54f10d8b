#pragma once
// Blocks.Sources.Constant: generate a constant signal (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  k = 1   constant output value
//   equations   y = k
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Constant : public domains::blocks::SO {
 public:
  Constant() { k = parameter("k", "", 1.0, "Constant output value"); }
  void equations(model::Equations& eq) const override { eq.add(y == k); }

 private:
  model::Expr k;
};

}  // namespace causeway::components::blocks
