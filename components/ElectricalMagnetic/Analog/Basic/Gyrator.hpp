#pragma once
// ElectricalMagnetic.Analog.Basic.Gyrator: gyrator (MSL 4.0).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1, i1, v2, i2 (TwoPort)
//   parameters  G1 [S] = 1   primary gyration conductance
//               G2 [S] = 1   secondary gyration conductance
//   equations   TwoPort, and  i1 = G2*v2;  i2 = -G1*v1
// With G1 = G2 = G, a capacitor C at port 2 is seen at port 1 as an inductor
// L = C/G^2.
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class Gyrator : public TwoPort {
 public:
  Gyrator();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr G1, G2;
};

}  // namespace causeway::components::electrical
