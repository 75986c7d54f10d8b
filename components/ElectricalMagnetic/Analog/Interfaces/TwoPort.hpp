#pragma once
// ElectricalMagnetic.Analog.Interfaces.TwoPort: component with two electrical
// ports, including current (MSL 4.0, with its base FourPin).
//   connectors  p1, n1 (port 1), p2, n2 (port 2) (Pin)
//   variables   v1 = p1.v - n1.v [V], i1 = p1.i [A],
//               v2 = p2.v - n2.v [V], i2 = p2.i [A]
//   equations   v1 = p1.v - n1.v;  v2 = p2.v - n2.v;  i1 = p1.i;  i2 = p2.i  (FourPin)
//               0 = p1.i + n1.i;  0 = p2.i + n2.i
// 8 pin variables + 4 = 12 unknowns, 4 flows: a component on it states 2 equations.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class TwoPort : public model::Component {
 public:
  TwoPort();
  void equations(model::Equations& eq) const override;

 protected:
  domains::electrical::PositivePin& p1;
  domains::electrical::NegativePin& n1;
  domains::electrical::PositivePin& p2;
  domains::electrical::NegativePin& n2;
  model::Expr v1, v2, i1, i2;
};

}  // namespace causeway::components::electrical
