#pragma once
// ElectricalMagnetic.Analog.Interfaces.OnePort: two pins, one current through.
//   connectors  p (positive), n (negative)
//   variables   v = p.v - n.v [V], i = p.i [A] (from p to n)
//   equations   v = p.v - n.v;  0 = p.i + n.i;  i = p.i
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::domains::electrical {

class OnePort : public model::Component {
 public:
  OnePort()
      : p(connector<PositivePin>("p")), n(connector<NegativePin>("n")) {
    v = variable("v", "V", {.description = "Voltage drop from p to n"});
    i = variable("i", "A", {.description = "Current flowing from p through the component to n"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(v == p.v - n.v);
    eq.add(0.0 == p.i + n.i);
    eq.add(i == p.i);
  }

 protected:
  PositivePin& p;
  NegativePin& n;
  model::Expr v, i;
};

// ElectricalMagnetic.Analog.Interfaces.TwoPin: two pins and the voltage between them.
class TwoPin : public model::Component {
 public:
  TwoPin() : p(connector<PositivePin>("p")), n(connector<NegativePin>("n")) {
    v = variable("v", "V", {.description = "Voltage drop from p to n"});
  }
  void equations(model::Equations& eq) const override { eq.add(v == p.v - n.v); }

 protected:
  PositivePin& p;
  NegativePin& n;
  model::Expr v;
};

}  // namespace causeway::domains::electrical
