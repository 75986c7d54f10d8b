#pragma once
// Thermal.HeatTransfer.Celsius.TemperatureSensor: absolute temperature sensor
// in degree Celsius (MSL 4.0). Ideal: no heat flows into it, no lag.
//   connectors  port (HeatPort_a), T (RealOutput) [degC]
//   equations   T = port.T - 273.15  (Modelica.Units.Conversions.to_degC);  port.Q_flow = 0
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal::celsius {

// 0 degC in Kelvin (Modelica.Constants.T_zero = -273.15 degC).
inline constexpr double kZeroCelsius = 273.15;

class TemperatureSensor : public model::Component {
 public:
  TemperatureSensor();
  void equations(model::Equations& eq) const override;

 private:
  domains::thermal::HeatPort_a& port;
  model::Expr T;
};

}  // namespace causeway::components::thermal::celsius
