#pragma once
// Thermal.HeatTransfer.Sensors.HeatFlowSensor: heat flow rate sensor (MSL 4.0).
// Ideal: no temperature drop across it, no energy stored.
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b), Q_flow (RealOutput) [W]
//   equations   port_a.T = port_b.T;  port_a.Q_flow + port_b.Q_flow = 0;  Q_flow = port_a.Q_flow
// Q_flow is positive when heat flows from port_a to port_b.
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class HeatFlowSensor : public model::Component {
 public:
  HeatFlowSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& port_a;
  domains::thermal::HeatPort_b& port_b;
  model::Expr Q_flow;
};

}  // namespace causeway::components::thermal
