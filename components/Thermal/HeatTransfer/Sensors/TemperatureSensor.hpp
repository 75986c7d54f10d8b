#pragma once
// Thermal.HeatTransfer.Sensors.TemperatureSensor: absolute temperature sensor
// in Kelvin (MSL 4.0). Ideal: no heat flows into it, no lag.
//   connectors  port (HeatPort_a), T (RealOutput) [K]
//   equations   T = port.T;  port.Q_flow = 0
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class TemperatureSensor : public model::Component {
 public:
  TemperatureSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& port;
  model::Expr T;
};

}  // namespace causeway::components::thermal
