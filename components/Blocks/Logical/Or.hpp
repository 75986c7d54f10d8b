#pragma once
// Blocks.Logical.Or: Logical 'or': y = u1 or u2 (MSL 4.0).
//   connectors  u1, u2 (BooleanInput), y (BooleanOutput)
//   equations   y = u1 or u2
#include "components/Blocks/Logical/partial_blocks.hpp"

namespace causeway::components::blocks {

class Or : public BooleanSI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == symbolic::Expr::create(symbolic::Op::Or, {u1, u2})); }
};

}  // namespace causeway::components::blocks
