#pragma once
// Blocks.Math.Add: output the sum of the two inputs (MSL 4.0).
//   connectors  u1, u2 (RealInput), y (RealOutput)
//   parameters  k1 = +1   gain of input signal 1
//               k2 = +1   gain of input signal 2
//   equations   y = k1*u1 + k2*u2
#include "domains/blocks/SI2SO.hpp"

namespace causeway::components::blocks {

class Add : public domains::blocks::SI2SO {
 public:
  Add() {
    k1 = parameter("k1", "", 1.0, "Gain of input signal 1");
    k2 = parameter("k2", "", 1.0, "Gain of input signal 2");
  }
  void equations(model::Equations& eq) const override { eq.add(y == k1 * u1 + k2 * u2); }

 private:
  model::Expr k1, k2;
};

}  // namespace causeway::components::blocks
