#pragma once
// Thermal.HeatTransfer.Sources.FixedTemperature: fixed temperature boundary
// condition in Kelvin (MSL 4.0).
//   connectors  port (HeatPort_b)
//   parameters  T [K] = 293.15   fixed temperature at port
//   equations   port.T = T
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class FixedTemperature : public model::Component {
 public:
  FixedTemperature() : port(connector<domains::thermal::HeatPort_b>("port")) {
    T = parameter("T", "K", 293.15, "Fixed temperature at port");
  }
  void equations(model::Equations& eq) const override { eq.add(port.T == T); }

 private:
  domains::thermal::HeatPort_b& port;
  model::Expr T;
};

}  // namespace causeway::components::thermal
