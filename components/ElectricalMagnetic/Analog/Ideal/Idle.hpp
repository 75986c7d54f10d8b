#pragma once
// ElectricalMagnetic.Analog.Ideal.Idle: idle branch (MSL 4.0).
//   connectors  p, n (Pin)
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and  i = 0
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Idle : public domains::electrical::OnePort {
 public:
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(i == 0.0);
  }
};

}  // namespace causeway::components::electrical
