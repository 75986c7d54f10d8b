#pragma once
// Blocks.Continuous.PI: proportional-integral controller, k*(1 + 1/(T*s))
// (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k           = 1   gain
//               T     [s]   = 1   time constant (T > 0 required)
//               x_start     = 0   initial or guess value of the state
//   variables   x (start x_start)  state of the block
//   equations   der(x) = u/T
//               y      = k*(x + u)
// MSL's default initType is NoInit: x starts from x_start unless the
// netlist gives an initial equation. initType and y_start are not offered.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class PI : public domains::blocks::SISO {
 public:
  PI();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, T, x_start, x;
};

}  // namespace causeway::components::blocks
