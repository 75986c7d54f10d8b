#pragma once
// Blocks.Continuous.FirstOrder: first order transfer function block,
// k/(T*s + 1) (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start)
//   parameters  k              = 1        gain
//               T        [s]   = 1        time constant
//               initType       = NoInit   NoInit, SteadyState, InitialState, InitialOutput
//               y_start        = 0        initial or guess value of the output (= state)
//   equations   der(y) = (k*u - y)/T
//   initial     SteadyState: der(y) = 0 (y = k*u);  InitialState or InitialOutput: y = y_start
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class FirstOrder : public InitializedBlock<domains::blocks::SISO> {
 public:
  FirstOrder();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, T, y_start;
};

}  // namespace causeway::components::blocks
