#pragma once
// ElectricalMagnetic.Analog.Basic.HeatingResistor: temperature dependent
// electrical resistor whose loss power heats its heat port (MSL 4.0, with
// the ConditionalHeatPort(T = T_ref, useHeatPort = true)).
//   connectors  p, n (Pin); heatPort (HeatPort_a) if useHeatPort
//   parameters  R_ref [Ohm] = 1        resistance at temperature T_ref
//               T_ref [K]   = 300.15   reference temperature
//               alpha [1/K] = 0        temperature coefficient of resistance
//               useHeatPort = true     false: no heat port, the device is at T
//               T     [K]   = T_ref    fixed device temperature if useHeatPort = false
//   variables   v [V], i [A] (OnePort); R [Ohm]; LossPower [W]; T_heatPort [K]
//   equations   OnePort, and
//               R = R_ref*(1 + alpha*(T_heatPort - T_ref))
//               v = R*i
//               LossPower = v*i
//               T_heatPort = heatPort.T;  heatPort.Q_flow = -LossPower   (useHeatPort)
//               T_heatPort = T                                        (otherwise)
#include <optional>

#include "components/ElectricalMagnetic/Analog/Interfaces/ConditionalHeatPort.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class HeatingResistor : public domains::electrical::OnePort {
 public:
  HeatingResistor();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr R_ref, T_ref, alpha, R;
  std::optional<ConditionalHeatPort> heat_;  // declared after R, which precedes LossPower
};

}  // namespace causeway::components::electrical
