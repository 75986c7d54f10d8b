#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealTransformer: ideal transformer core
// with or without magnetization (MSL 4.0), here the form without
// magnetization (considerMagnetization = false).
//   connectors  p1, n1 (primary), p2, n2 (secondary) (Pin)
//   parameters  n = 1   turns ratio primary:secondary voltage
//   variables   v1 = p1.v - n1.v [V], i1 = p1.i [A],
//               v2 = p2.v - n2.v [V], i2 = p2.i [A] (TwoPort)
//   equations   TwoPort (0 = p1.i + n1.i, 0 = p2.i + n2.i), and
//               v1 = n*v2
//               i2 = -n*i1
// No energy is stored: v1*i1 + v2*i2 = 0 at every instant.
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class IdealTransformer : public TwoPort {
 public:
  IdealTransformer() { n = parameter("n", "1", 1.0, "Turns ratio primary:secondary voltage"); }
  void equations(model::Equations& eq) const override;

 private:
  model::Expr n;
};

}  // namespace causeway::components::electrical
