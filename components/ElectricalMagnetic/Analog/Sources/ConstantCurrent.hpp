#pragma once
// ElectricalMagnetic.Analog.Sources.ConstantCurrent: source for constant current (MSL 4.0).
// The current I flows from p through the source to n, so with I > 0 it leaves
// the source at n and returns at p.
//   connectors  p, n (Pin)
//   parameters  I [A] = 1   value of the constant current
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and  i = I
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class ConstantCurrent : public domains::electrical::OnePort {
 public:
  ConstantCurrent() { I = parameter("I", "A", 1.0, "Value of constant current"); }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(i == I);
  }

 private:
  model::Expr I;
};

}  // namespace causeway::components::electrical
