#pragma once
// ElectricalMagnetic.Analog.Sensors.VoltageSensor: ideal voltmeter (MSL 4.0).
//   connectors  p, n (Pin); v (Blocks.Interfaces.RealOutput) [V]
//   equations   p.i = 0;  n.i = 0;  v = p.v - n.v
#include "core/model/component.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class VoltageSensor : public model::Component {
 public:
  VoltageSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  model::Expr v;
};

}  // namespace causeway::components::electrical
