#pragma once
// Blocks.Logical.Not: Logical 'not': y = not u (MSL 4.0).
//   connectors  u (BooleanInput), y (BooleanOutput)
//   equations   y = not u
#include "components/Blocks/Logical/partial_blocks.hpp"

namespace causeway::components::blocks {

class Not : public BooleanSISO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == symbolic::Expr::create(symbolic::Op::Not, {u})); }
};

}  // namespace causeway::components::blocks
