#pragma once
// ElectricalMagnetic.Analog.Sensors.CurrentSensor: ideal ammeter (MSL 4.0).
//   connectors  p, n (Pin); i (Blocks.Interfaces.RealOutput) [A]
//   equations   p.v = n.v;  p.i + n.i = 0;  i = p.i   (current from p to n)
#include "core/model/component.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class CurrentSensor : public model::Component {
 public:
  CurrentSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  model::Expr i;
};

}  // namespace causeway::components::electrical
