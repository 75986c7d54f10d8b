#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealClosingSwitch: ideal electrical closer (MSL 4.0).
//   connectors  p, n (Pin); control (BooleanInput: true closes the switch)
//   parameters  Ron  [Ohm] = 1e-5   closed switch resistance
//               Goff [S]   = 1e-5   opened switch conductance
//               (MSL's useHeatPort = false)
//   variables   v [V], i [A] (OnePort); s (curve parameter)
//   equations   OnePort, and
//               v = s*(if control then Ron else 1)
//               i = s*(if control then 1 else Goff)
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class IdealClosingSwitch : public domains::electrical::OnePort {
 public:
  IdealClosingSwitch();
  void equations(model::Equations& eq) const override;

 private:
  domains::blocks::BooleanInput& control;
  model::Expr Ron, Goff, s;
};

}  // namespace causeway::components::electrical
