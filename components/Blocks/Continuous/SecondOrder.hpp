#pragma once
// Blocks.Continuous.SecondOrder: second order transfer function block,
// k/((s/w)^2 + 2*D*(s/w) + 1) (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start)
//   parameters  k                = 1        gain
//               w        [rad/s] = 1        angular frequency
//               D                = 1        damping
//               initType         = NoInit   NoInit, SteadyState, InitialState, InitialOutput
//               y_start          = 0        initial or guess value of the output (= state)
//               yd_start         = 0        initial or guess value of the derivative of the output
//   variables   yd (start yd_start)  derivative of y
//   equations   der(y)  = yd
//               der(yd) = w*(w*(k*u - y) - 2*D*yd)
//   initial     SteadyState: der(y) = 0, der(yd) = 0;
//               InitialState or InitialOutput: y = y_start, yd = yd_start
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class SecondOrder : public InitializedBlock<domains::blocks::SISO> {
 public:
  SecondOrder();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, w, D, y_start, yd_start, yd;
};

}  // namespace causeway::components::blocks
