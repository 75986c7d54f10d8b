#pragma once
// Blocks.Math.Feedback: output the difference between the commanded and the feedback input
// (MSL 4.0).
//   connectors  u1 (RealInput, commanded), u2 (RealInput, feedback), y (RealOutput)
//   equations   y = u1 - u2
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Feedback : public domains::blocks::SI2SO {
 public:
  void equations(model::Equations& eq) const override { eq.add(y == u1 - u2); }
};

}  // namespace causeway::components::blocks
