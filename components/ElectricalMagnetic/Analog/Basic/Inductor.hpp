#pragma once
// ElectricalMagnetic.Analog.Basic.Inductor: ideal linear electrical inductor (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  L [H] = 1   inductance
//   variables   v [V], i [A] (start 0) (OnePort)
//   equations   OnePort, and  L*der(i) = v
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Inductor : public domains::electrical::OnePort {
 public:
  Inductor() {
    L = parameter("L", "H", 1.0, "Inductance");
    find_variable("i")->start = 0.0;  // MSL: extends OnePort(i(start=0))
  }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(L * der(i) == v);
  }

 private:
  model::Expr L;
};

}  // namespace causeway::components::electrical
