#pragma once
// ElectricalMagnetic.Analog.Basic.Capacitor: ideal linear electrical capacitor (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  C [F] = 1   capacitance
//   variables   v [V] (start 0), i [A] (OnePort)
//   equations   OnePort, and  C*der(v) = i
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Capacitor : public domains::electrical::OnePort {
 public:
  Capacitor() {
    C = parameter("C", "F", 1.0, "Capacitance");
    find_variable("v")->start = 0.0;  // MSL: extends OnePort(v(start=0))
  }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(C * der(v) == i);
  }

 private:
  model::Expr C;
};

}  // namespace causeway::components::electrical
