#pragma once
// Thermal.HeatTransfer.Components.BodyRadiation: lumped thermal element for
// radiation heat transfer between two surfaces (MSL 4.0).
//   connectors  port_a (HeatPort_a), port_b (HeatPort_b)
//   parameters  Gr [m2] = 1   net radiation conductance between two surfaces
//   variables   Q_flow [W], dT [K] (Element1D)
//   equations   Element1D, and  Q_flow = Gr*sigma*(port_a.T^4 - port_b.T^4)
// sigma = 5.670374419e-8 W/(m2.K4), the Stefan-Boltzmann constant. For two
// parallel plates of area A and emissivities e_a, e_b:
// Gr = A/(1/e_a + 1/e_b - 1) (MSL documentation).
#include "domains/thermal/Element1D.hpp"

namespace causeway::components::thermal {

// Stefan-Boltzmann constant [W/(m2.K4)]: Modelica.Constants.sigma (CODATA 2018).
inline constexpr double kStefanBoltzmann = 5.670374419e-8;

class BodyRadiation : public domains::thermal::Element1D {
 public:
  BodyRadiation() {
    Gr = parameter("Gr", "m2", 1.0, "Net radiation conductance between two surfaces (see docu)");
  }
  void equations(model::Equations& eq) const override {
    Element1D::equations(eq);
    eq.add(Q_flow == Gr * kStefanBoltzmann * (pow(port_a.T, 4.0) - pow(port_b.T, 4.0)));
  }

 private:
  model::Expr Gr;
};

}  // namespace causeway::components::thermal
