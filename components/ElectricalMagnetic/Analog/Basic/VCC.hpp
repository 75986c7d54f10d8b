#pragma once
// ElectricalMagnetic.Analog.Basic.VCC: linear voltage-controlled current source (MSL 4.0).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1, i1, v2, i2 (TwoPort)
//   parameters  transConductance [S] = 1   transconductance
//   equations   TwoPort, and  i2 = v1*transConductance;  i1 = 0
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class VCC : public TwoPort {
 public:
  VCC();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr transConductance;
};

}  // namespace causeway::components::electrical
