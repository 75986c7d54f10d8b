#pragma once
// ElectricalMagnetic.Analog.Sources.ConstantVoltage: source for constant voltage (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  V [V] = 1   value of the constant voltage
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and  v = V
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class ConstantVoltage : public domains::electrical::OnePort {
 public:
  ConstantVoltage() { V = parameter("V", "V", 1.0, "Value of constant voltage"); }
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(v == V);
  }

 private:
  model::Expr V;
};

}  // namespace causeway::components::electrical
