#pragma once
// ElectricalMagnetic.Analog.Sources.SignalVoltage: generic voltage source driven by a signal (MSL 4.0).
//   connectors  p, n (Pin); v (RealInput [V]): the voltage of the source
//   variables   i [A]
//   equations   v = p.v - n.v;  0 = p.i + n.i;  i = p.i  (v is the input's value)
#include "domains/blocks/RealSignal.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class SignalVoltage : public model::Component {
 public:
  SignalVoltage();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  domains::blocks::RealInput& v;
  model::Expr i;
};

}  // namespace causeway::components::electrical
