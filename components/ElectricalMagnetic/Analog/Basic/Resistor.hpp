#pragma once
// ElectricalMagnetic.Analog.Basic.Resistor: ideal linear electrical resistor,
// temperature dependent (MSL 4.0, with the conditional heat port off, so the
// device temperature is the parameter T).
//   connectors  p, n (Pin)
//   parameters  R      [Ohm] = 1        resistance at temperature T_ref
//               T_ref  [K]   = 300.15   reference temperature
//               alpha  [1/K] = 0        temperature coefficient of resistance
//               T      [K]   = T_ref    fixed device temperature
//   variables   v [V], i [A] (OnePort); R_actual [Ohm]; LossPower [W]
//   equations   OnePort, and
//               R_actual = R*(1 + alpha*(T - T_ref))
//               v = R_actual*i
//               LossPower = v*i
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Resistor : public domains::electrical::OnePort {
 public:
  Resistor();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr R, T_ref, alpha, T, R_actual, LossPower;
};

}  // namespace causeway::components::electrical
