#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.Cuboid: flux tube
// with rectangular cross-section, fixed shape (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  l [m] = 0.01   length in direction of flux
//               a [m] = 0.01   width of rectangular cross-section
//               b [m] = 0.01   height of rectangular cross-section
//               and those of BaseClasses.FixedShape (nonLinearPermeability, mu_rConst, material)
//   variables   BaseClasses.FixedShape (V_m, Phi, R_m, G_m, B, A, H, mu_r, B_N)
//   equations   BaseClasses.FixedShape, and  A = a*b;  G_m = mu_0*mu_r*A/l
#include "components/ElectricalMagnetic/Magnetic/FluxTubes/BaseClasses/FixedShape.hpp"

namespace causeway::components::magnetic {

class Cuboid : public FixedShape {
 public:
  Cuboid() {
    l = parameter("l", "m", 0.01, "Length in direction of flux");
    a = parameter("a", "m", 0.01, "Width of rectangular cross-section");
    b = parameter("b", "m", 0.01, "Height of rectangular cross-section");
  }
  void equations(model::Equations& eq) const override {
    FixedShape::equations(eq);
    eq.add(A == a * b);
    eq.add(G_m == mu_0 * mu_r * A / l);
  }

 private:
  model::Expr l, a, b;
};

}  // namespace causeway::components::magnetic
