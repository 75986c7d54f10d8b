#pragma once
// Thermal.HeatTransfer.Sources.PrescribedTemperature: variable temperature
// boundary condition in Kelvin (MSL 4.0).
//   connectors  port (HeatPort_b), T (RealInput) [K]
//   equations   port.T = T
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class PrescribedTemperature : public model::Component {
 public:
  PrescribedTemperature();
  void equations(model::Equations& eq) const override { eq.add(port.T == T); }

 private:
  domains::thermal::HeatPort_b& port;
  model::Expr T;
};

}  // namespace causeway::components::thermal
