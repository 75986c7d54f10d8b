#pragma once
// Thermal.HeatTransfer.Interfaces.Element1D: a lumped element between two heat
// ports that transports heat without storing it (MSL 4.0).
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b)
//   variables   Q_flow [W]  heat flow rate from port_a to port_b
//               dT     [K]  port_a.T - port_b.T
//   equations   dT = port_a.T - port_b.T;  port_a.Q_flow = Q_flow;  port_b.Q_flow = -Q_flow
#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::domains::thermal {

class Element1D : public model::Component {
 public:
  Element1D() : port_a(connector<HeatPort_a>("port_a")), port_b(connector<HeatPort_b>("port_b")) {
    Q_flow = variable("Q_flow", "W", {.description = "Heat flow rate from port_a -> port_b"});
    dT = variable("dT", "K", {.description = "Temperature difference port_a.T - port_b.T"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(dT == port_a.T - port_b.T);
    eq.add(port_a.Q_flow == Q_flow);
    eq.add(port_b.Q_flow == -Q_flow);
  }

 protected:
  HeatPort_a& port_a;
  HeatPort_b& port_b;
  model::Expr Q_flow, dT;
};

}  // namespace causeway::domains::thermal
