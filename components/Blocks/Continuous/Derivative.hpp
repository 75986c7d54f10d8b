#pragma once
// Blocks.Continuous.Derivative: approximated derivative block (MSL 4.0),
// the transfer function k*s/(T*s + 1).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k           = 1      gain
//               T     [s]   = 0.01   time constant (T > 0 required; smaller is more ideal)
//               x_start     = 0      initial or guess value of the state
//   variables   x (start x_start)    state of the block
//   equations   der(x) = if zeroGain then 0 else (u - x)/T
//               y      = if zeroGain then 0 else k/T*(u - x)
//               with zeroGain = abs(k) < Modelica.Constants.eps
// MSL's default initType is NoInit: x starts from x_start unless the
// netlist gives an initial equation. initType and y_start are not offered.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Derivative : public domains::blocks::SISO {
 public:
  Derivative();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, T, x_start, x;
};

}  // namespace causeway::components::blocks
