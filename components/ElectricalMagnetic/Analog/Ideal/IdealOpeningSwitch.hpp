#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealOpeningSwitch: ideal electrical opener (MSL 4.0).
//   connectors  p, n (Pin); control (BooleanInput: true opens the switch)
//   parameters  Ron  [Ohm] = 1e-5   closed switch resistance
//               Goff [S]   = 1e-5   opened switch conductance
//               (MSL's useHeatPort = false)
//   variables   v [V], i [A] (OnePort); s (curve parameter)
//   equations   OnePort, and
//               v = s*(if control then 1 else Ron)
//               i = s*(if control then Goff else 1)
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class IdealOpeningSwitch : public domains::electrical::OnePort {
 public:
  IdealOpeningSwitch();
  void equations(model::Equations& eq) const override;

 private:
  domains::blocks::BooleanInput& control;
  model::Expr Ron, Goff, s;
};

}  // namespace causeway::components::electrical
