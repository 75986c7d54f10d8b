#pragma once
// Blocks.Continuous.FirstOrder: first order transfer function block,
// k/(T*s + 1) (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start)
//   parameters  k           = 1   gain
//               T     [s]   = 1   time constant
//               y_start     = 0   initial or guess value of the output (= state)
//   equations   der(y) = (k*u - y)/T
// MSL's default initType is NoInit: y starts from y_start unless the
// netlist gives an initial equation. initType is not offered.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class FirstOrder : public domains::blocks::SISO {
 public:
  FirstOrder();
  void equations(model::Equations& eq) const override { eq.add(der(y) == (k * u - y) / T); }

 private:
  model::Expr k, T, y_start;
};

}  // namespace causeway::components::blocks
