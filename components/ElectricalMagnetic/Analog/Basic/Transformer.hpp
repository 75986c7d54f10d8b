#pragma once
// ElectricalMagnetic.Analog.Basic.Transformer: transformer with two ports (MSL 4.0).
//   connectors  p1, n1 (primary), p2, n2 (secondary) (Pin)
//   parameters  L1 [H] = 1   primary inductance
//               L2 [H] = 1   secondary inductance
//               M  [H] = 1   coupling inductance
//   variables   v1, i1 (start 0), v2, i2 (start 0) (TwoPort);
//               dv [V]  difference between the voltage drops over the primary and
//                       the secondary inductor
//   equations   TwoPort, and
//               v1 = L1*der(i1) + M*der(i2)
//               dv = (L1 - M)*der(i1) + (M - L2)*der(i2)
//               v2 = v1 - dv                 (that is, v2 = M*der(i1) + L2*der(i2))
// MSL writes v2 through dv so that with L1 = L2 = M (a perfectly coupled
// transformer, one state less) the index reduction finds the one state.
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class Transformer : public TwoPort {
 public:
  Transformer();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr L1, L2, M, dv;
};

}  // namespace causeway::components::electrical
