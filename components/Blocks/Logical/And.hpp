#pragma once
// Blocks.Logical.And: Logical 'and': y = u1 and u2 (MSL 4.0).
//   connectors  u1, u2 (BooleanInput), y (BooleanOutput)
//   equations   y = u1 and u2
#include "components/Blocks/Logical/partial_blocks.hpp"

namespace causeway::components::blocks {

class And : public BooleanSI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == symbolic::Expr::create(symbolic::Op::And, {u1, u2})); }
};

}  // namespace causeway::components::blocks
