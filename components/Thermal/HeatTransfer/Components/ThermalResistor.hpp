#pragma once
// Thermal.HeatTransfer.Components.ThermalResistor: lumped thermal element
// transporting heat without storing it (MSL 4.0).
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b)
//   parameters  R [K/W] = 1   constant thermal resistance of material
//   variables   Q_flow [W], dT [K] (Element1D)
//   equations   Element1D, and  dT = R*Q_flow
#include "domains/thermal/Element1D.hpp"

namespace causeway::components::thermal {

class ThermalResistor : public domains::thermal::Element1D {
 public:
  ThermalResistor() { R = parameter("R", "K/W", 1.0, "Constant thermal resistance of material"); }
  void equations(model::Equations& eq) const override {
    Element1D::equations(eq);
    eq.add(dT == R * Q_flow);
  }

 private:
  model::Expr R;
};

}  // namespace causeway::components::thermal
