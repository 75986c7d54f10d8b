#pragma once
// ElectricalMagnetic.Analog.Basic.CCC: linear current-controlled current source (MSL 4.0).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1, i1, v2, i2 (TwoPort)
//   parameters  gain = 1   current gain
//   equations   TwoPort, and  i2 = i1*gain;  v1 = 0
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class CCC : public TwoPort {
 public:
  CCC();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr gain;
};

}  // namespace causeway::components::electrical
