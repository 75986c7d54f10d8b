#pragma once
// ElectricalMagnetic.Analog.Basic.Conductor: ideal linear electrical conductor,
// temperature dependent (MSL 4.0, with the conditional heat port off).
//   connectors  p, n (Pin)
//   parameters  G      [S]   = 1        conductance at temperature T_ref
//               T_ref  [K]   = 300.15   reference temperature
//               alpha  [1/K] = 0        temperature coefficient of conductance
//               T      [K]   = T_ref    fixed device temperature
//   variables   v [V], i [A] (OnePort); G_actual [S]; LossPower [W]
//   equations   OnePort, and
//               G_actual = G/(1 + alpha*(T - T_ref))
//               i = G_actual*v
//               LossPower = v*i
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class Conductor : public domains::electrical::OnePort {
 public:
  Conductor();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr G, T_ref, alpha, T, G_actual, LossPower;
};

}  // namespace causeway::components::electrical
