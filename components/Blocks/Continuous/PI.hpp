#pragma once
// Blocks.Continuous.PI: proportional-integral controller, k*(1 + 1/(T*s))
// (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k              = 1        gain
//               T        [s]   = 1        time constant (T > 0 required)
//               initType       = NoInit   NoInit, SteadyState, InitialState, InitialOutput
//               x_start        = 0        initial or guess value of the state
//               y_start        = 0        initial value of the output
//   variables   x (start x_start)  state of the block
//   equations   der(x) = u/T
//               y      = k*(x + u)
//   initial     SteadyState: der(x) = 0 (u = 0);  InitialState: x = x_start;
//               InitialOutput: y = y_start
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class PI : public InitializedBlock<domains::blocks::SISO> {
 public:
  PI();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, T, x_start, y_start, x;
};

}  // namespace causeway::components::blocks
