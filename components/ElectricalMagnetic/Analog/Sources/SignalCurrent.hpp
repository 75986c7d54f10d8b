#pragma once
// ElectricalMagnetic.Analog.Sources.SignalCurrent: generic current source driven by a signal (MSL 4.0).
//   connectors  p, n (Pin); i (RealInput [A]): the current of the source
//   variables   v [V]
//   equations   v = p.v - n.v;  0 = p.i + n.i;  i = p.i  (i is the input's value)
#include "domains/blocks/RealSignal.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class SignalCurrent : public model::Component {
 public:
  SignalCurrent();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  domains::blocks::RealInput& i;
  model::Expr v;
};

}  // namespace causeway::components::electrical
