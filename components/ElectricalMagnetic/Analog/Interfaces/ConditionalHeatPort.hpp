#pragma once
// MSL's Modelica.Electrical.Analog.Interfaces.ConditionalHeatPort, as a part
// an analog component owns (Resistor, Conductor, Diode, the ideal switches
// and semiconductors):
//   parameters  useHeatPort = false  (Boolean; structural: evaluated when the model is built)
//               T [K] = 293.15 (the owner may bind it, Resistor: T_ref; the
//                       ideal switches fix it: MSL's `final T = 293.15`)
//   connector   heatPort (Thermal.HeatTransfer.Interfaces.HeatPort_a), only if useHeatPort
//   variables   LossPower [W]  loss power leaving the component via heatPort
//               T_heatPort [K] temperature of heatPort
//   equations   useHeatPort:  T_heatPort = heatPort.T;  heatPort.Q_flow = -LossPower
//               otherwise:    T_heatPort = T (the loss flows to an implicit ambient)
// The owner states LossPower (MSL: LossPower = v*i) and uses T_heatPort for
// its temperature dependence.
//
// With the port off, T_heatPort is declared as a parameter bound to T rather
// than a variable with T_heatPort = T: the same value under the same name,
// known when the model is built.
//
// Kind::Heating is MSL's HeatingResistor and HeatingDiode, which extend it
// with useHeatPort = true: useHeatPort defaults to true and, with the port
// off, T_heatPort is a variable [K] (start 293.15) with T_heatPort = T.
#include "components/Thermal/HeatTransfer/Interfaces/conditional_heat_port.hpp"
#include "core/model/component.hpp"

namespace causeway::components::electrical {

class ConditionalHeatPort {
 public:
  enum class Kind { Conditional, Heating };
  // T_default: the default of the fixed device temperature T.
  // T_final: MSL's `final T = T_default`, no parameter T to modify.
  ConditionalHeatPort(model::Component& owner, const model::Expr& T_default, bool T_final = false,
                      Kind kind = Kind::Conditional);
  // Makes the heat port and T_heatPort (from the owner's configure()).
  void configure(const model::ParameterEvaluator& value);
  bool enabled() const { return port_.enabled(); }
  // The port's two equations, when it is enabled (Kind::Heating without the
  // port: T_heatPort = T).
  void equations(model::Equations& eq) const;

  const model::Expr& LossPower() const { return loss_power_; }
  // Valid after configure().
  const model::Expr& T_heatPort() const { return T_heatPort_; }

 private:
  model::Component& owner_;
  Kind kind_;
  thermal::ConditionalHeatPort port_;  // useHeatPort, heatPort, Q_flow = -LossPower
  model::Expr T_, loss_power_, T_heatPort_;
};

}  // namespace causeway::components::electrical
