#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.HollowCylinderAxialFlux:
// (hollow) cylinder with axial flux, fixed shape (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  l   [m] = 0.01   axial length (in direction of flux)
//               r_i [m] = 0      inner radius of hollow cylinder (zero for cylinder)
//               r_o [m] = 0.01   outer radius of (hollow) cylinder
//               and those of BaseClasses.FixedShape (nonLinearPermeability, mu_rConst, material)
//   variables   BaseClasses.FixedShape (V_m, Phi, R_m, G_m, B, A, H, mu_r, B_N)
//   equations   BaseClasses.FixedShape, and  A = pi*(r_o^2 - r_i^2);  G_m = mu_0*mu_r*A/l
#include <numbers>

#include "components/ElectricalMagnetic/Magnetic/FluxTubes/BaseClasses/FixedShape.hpp"

namespace causeway::components::magnetic {

class HollowCylinderAxialFlux : public FixedShape {
 public:
  HollowCylinderAxialFlux() {
    l = parameter("l", "m", 0.01, "Axial length (in direction of flux)");
    r_i = parameter("r_i", "m", 0.0, "Inner radius of hollow cylinder (zero for cylinder)");
    r_o = parameter("r_o", "m", 0.01, "Outer radius of (hollow) cylinder");
  }
  void equations(model::Equations& eq) const override {
    FixedShape::equations(eq);
    eq.add(A == std::numbers::pi * (r_o * r_o - r_i * r_i));
    eq.add(G_m == mu_0 * mu_r * A / l);
  }

 private:
  model::Expr l, r_i, r_o;
};

}  // namespace causeway::components::magnetic
