#pragma once
// Thermal.HeatTransfer.Components.HeatCapacitor: lumped thermal element storing
// heat (MSL 4.0).
//   connectors  port (HeatPort_a)
//   parameters  C [J/K] = 1   heat capacity of the element (= cp*m)
//   variables   T     [K]   (start 293.15)  temperature of the element
//               der_T [K/s] (start 0)       time derivative of temperature (= der(T))
//   equations   T = port.T;  der_T = der(T);  C*der(T) = port.Q_flow
// The initial temperature is set with a modifier, e.g. `T: {start: 100 degC, fixed: true}`.
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class HeatCapacitor : public model::Component {
 public:
  HeatCapacitor();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& port;
  model::Expr C, T, der_T;
};

}  // namespace causeway::components::thermal
