#pragma once
// Blocks.Continuous.Derivative: approximated derivative block (MSL 4.0),
// the transfer function k*s/(T*s + 1).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k              = 1        gain
//               T        [s]   = 0.01     time constant (T > 0 required; smaller is more ideal)
//               initType       = NoInit   NoInit, SteadyState, InitialState, InitialOutput
//               x_start        = 0        initial or guess value of the state
//               y_start        = 0        initial value of the output
//   variables   x (start x_start)    state of the block
//   equations   der(x) = if zeroGain then 0 else (u - x)/T
//               y      = if zeroGain then 0 else k/T*(u - x)
//               with zeroGain = abs(k) < Modelica.Constants.eps
//   initial     SteadyState: der(x) = 0 (x = u);  InitialState: x = x_start;
//               InitialOutput: y = y_start, or x = u when zeroGain (MSL)
// With zeroGain, der(x) = 0 holds identically, so SteadyState takes x = u
// as InitialOutput does (MSL's der(x) = 0 would leave x undetermined).
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Derivative : public InitializedBlock<domains::blocks::SISO> {
 public:
  Derivative();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, T, x_start, y_start, x;
  bool zero_gain_ = false;  // of the configured k
};

}  // namespace causeway::components::blocks
