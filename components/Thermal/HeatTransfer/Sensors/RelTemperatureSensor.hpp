#pragma once
// Thermal.HeatTransfer.Sensors.RelTemperatureSensor: relative temperature
// sensor (MSL 4.0). Ideal: no heat flows into either port.
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b), T_rel (RealOutput) [K]
//   equations   T_rel = port_a.T - port_b.T;  port_a.Q_flow = 0;  port_b.Q_flow = 0
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class RelTemperatureSensor : public model::Component {
 public:
  RelTemperatureSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& port_a;
  domains::thermal::HeatPort_b& port_b;
  model::Expr T_rel;
};

}  // namespace causeway::components::thermal
