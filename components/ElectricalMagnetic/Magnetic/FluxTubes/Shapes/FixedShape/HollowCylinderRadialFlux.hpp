#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Shapes.FixedShape.HollowCylinderRadialFlux:
// hollow cylinder with radial flux, fixed shape (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  l   [m] = 0.01   width (orthogonal to flux direction)
//               r_i [m] = 0.01   inner radius of hollow cylinder
//               r_o [m] = 0.02   outer radius of hollow cylinder
//               and those of BaseClasses.FixedShape (nonLinearPermeability, mu_rConst, material)
//   variables   BaseClasses.FixedShape (V_m, Phi, R_m, G_m, B, A, H, mu_r, B_N)
//   equations   BaseClasses.FixedShape, and
//               A = l*pi*(r_o + r_i)   (area at the arithmetic mean radius: B and mu_r(B)
//                                       are those at the mean radius)
//               G_m = 2*pi*mu_0*mu_r*l/log(r_o/r_i)
#include <numbers>

#include "components/ElectricalMagnetic/Magnetic/FluxTubes/BaseClasses/FixedShape.hpp"

namespace causeway::components::magnetic {

class HollowCylinderRadialFlux : public FixedShape {
 public:
  HollowCylinderRadialFlux() {
    l = parameter("l", "m", 0.01, "Width (orthogonal to flux direction)");
    r_i = parameter("r_i", "m", 0.01, "Inner radius of hollow cylinder");
    r_o = parameter("r_o", "m", 0.02, "Outer radius of hollow cylinder");
  }
  void equations(model::Equations& eq) const override {
    FixedShape::equations(eq);
    eq.add(A == l * std::numbers::pi * (r_o + r_i));
    eq.add(G_m == 2.0 * std::numbers::pi * mu_0 * mu_r * l / log(r_o / r_i));
  }

 private:
  model::Expr l, r_i, r_o;
};

}  // namespace causeway::components::magnetic
