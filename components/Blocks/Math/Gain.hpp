#pragma once
// Blocks.Math.Gain: output the product of a gain value with the input signal (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k = 1   gain value multiplied with the input signal
//   equations   y = k*u
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Gain : public domains::blocks::SISO {
 public:
  Gain() { k = parameter("k", "", 1.0, "Gain value multiplied with input signal"); }
  void equations(model::Equations& eq) const override { eq.add(y == k * u); }

 private:
  model::Expr k;
};

}  // namespace causeway::components::blocks
