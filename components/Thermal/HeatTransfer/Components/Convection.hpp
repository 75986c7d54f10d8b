#pragma once
// Thermal.HeatTransfer.Components.Convection: lumped thermal element for heat
// convection between a solid and a fluid, with the convective thermal
// conductance as an input signal (MSL 4.0).
//   connectors  solid (HeatPort_a), fluid (HeatPort_b), Gc (RealInput) [W/K]
//   variables   Q_flow [W]  heat flow rate from solid -> fluid
//               dT     [K]  solid.T - fluid.T
//   equations   dT = solid.T - fluid.T;  solid.Q_flow = Q_flow;  fluid.Q_flow = -Q_flow
//               Q_flow = Gc*dT
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class Convection : public model::Component {
 public:
  Convection();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& solid;
  domains::thermal::HeatPort_b& fluid;
  model::Expr Gc, Q_flow, dT;
};

}  // namespace causeway::components::thermal
