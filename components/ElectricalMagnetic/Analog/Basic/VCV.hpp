#pragma once
// ElectricalMagnetic.Analog.Basic.VCV: linear voltage-controlled voltage source (MSL 4.0).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1, i1, v2, i2 (TwoPort)
//   parameters  gain = 1   voltage gain
//   equations   TwoPort, and  v2 = v1*gain;  i1 = 0
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class VCV : public TwoPort {
 public:
  VCV();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr gain;
};

}  // namespace causeway::components::electrical
