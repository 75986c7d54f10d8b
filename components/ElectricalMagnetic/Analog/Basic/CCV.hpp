#pragma once
// ElectricalMagnetic.Analog.Basic.CCV: linear current-controlled voltage source (MSL 4.0).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1, i1, v2, i2 (TwoPort)
//   parameters  transResistance [Ohm] = 1   transresistance
//   equations   TwoPort, and  v2 = i1*transResistance;  v1 = 0
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class CCV : public TwoPort {
 public:
  CCV();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr transResistance;
};

}  // namespace causeway::components::electrical
