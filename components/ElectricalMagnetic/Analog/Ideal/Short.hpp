#pragma once
// ElectricalMagnetic.Analog.Ideal.Short: short cut branch (MSL 4.0).
//   connectors  p, n (Pin)
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and  v = 0
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Short : public domains::electrical::OnePort {
 public:
  void equations(model::Equations& eq) const override {
    OnePort::equations(eq);
    eq.add(v == 0.0);
  }
};

}  // namespace causeway::components::electrical
