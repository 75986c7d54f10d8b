#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealOpAmp: ideal operational amplifier
// (norator-nullator pair) (MSL 4.0).
//   connectors  p1 (positive input), n1 (negative input), p2 (output), n2 (output reference)
//   variables   v1, i1 (left port), v2, i2 (right port) (TwoPort)
//   equations   TwoPort, and  v1 = 0;  i1 = 0
// The left port is a nullator (v1 = 0, i1 = 0); at the right port any v2 and
// any i2 are possible (norator), fixed by the surrounding feedback network.
#include "components/ElectricalMagnetic/Analog/Interfaces/TwoPort.hpp"

namespace causeway::components::electrical {

class IdealOpAmp : public TwoPort {
 public:
  void equations(model::Equations& eq) const override {
    TwoPort::equations(eq);
    eq.add(v1 == 0.0);
    eq.add(i1 == 0.0);
  }
};

}  // namespace causeway::components::electrical
