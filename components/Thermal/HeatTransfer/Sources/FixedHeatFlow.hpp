#pragma once
// Thermal.HeatTransfer.Sources.FixedHeatFlow: fixed heat flow boundary
// condition (MSL 4.0).
//   connectors  port (HeatPort_b)
//   parameters  Q_flow [W]   = 1        fixed heat flow rate at port (into the network)
//               T_ref  [K]   = 293.15   reference temperature
//               alpha  [1/K] = 0        temperature coefficient of heat flow rate
//   equations   port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref))
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class FixedHeatFlow : public model::Component {
 public:
  FixedHeatFlow();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_b& port;
  model::Expr Q_flow, T_ref, alpha;
};

}  // namespace causeway::components::thermal
