#pragma once
// Thermal.HeatTransfer.Components.ThermalConductor: lumped thermal element
// transporting heat without storing it (MSL 4.0).
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b)
//   parameters  G [W/K] = 1   constant thermal conductance of material
//   variables   Q_flow [W], dT [K] (Element1D)
//   equations   Element1D, and  Q_flow = G*dT
#include "domains/thermal/Element1D.hpp"

namespace causeway::components::thermal {

class ThermalConductor : public domains::thermal::Element1D {
 public:
  ThermalConductor() { G = parameter("G", "W/K", 1.0, "Constant thermal conductance of material"); }
  void equations(model::Equations& eq) const override {
    Element1D::equations(eq);
    eq.add(Q_flow == G * dT);
  }

 private:
  model::Expr G;
};

}  // namespace causeway::components::thermal
