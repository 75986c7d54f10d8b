#pragma once
// Mechanics.Translational.Components.SpringDamper: linear 1D translational
// spring and damper in parallel (MSL 4.0, with the conditional heat port off).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  c      [N/m]   = 1   spring constant
//               d      [N.s/m] = 0   damping constant
//               s_rel0 [m]     = 0   unstretched spring length
//   variables   s_rel [m], v_rel [m/s], f [N] (PartialCompliantWithRelativeStates);
//               f_c [N], f_d [N]; lossPower [W]
//   equations   PartialCompliantWithRelativeStates, and
//               f_c = c*(s_rel - s_rel0);  f_d = d*v_rel;  f = f_c + f_d;
//               lossPower = f_d*v_rel
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::components::translational {

class SpringDamper : public domains::translational::PartialCompliantWithRelativeStates {
 public:
  SpringDamper() {
    c = parameter("c", "N/m", 1.0, "Spring constant");
    d = parameter("d", "N.s/m", 0.0, "Damping constant");
    s_rel0 = parameter("s_rel0", "m", 0.0, "Unstretched spring length");
    f_c = variable("f_c", "N", {.description = "Spring force"});
    f_d = variable("f_d", "N", {.description = "Linear damping force"});
    lossPower = variable("lossPower", "W",
                         {.description = "Loss power leaving component via heatPort "
                                         "(> 0, if heat is flowing out of component)"});
  }
  void equations(model::Equations& eq) const override {
    PartialCompliantWithRelativeStates::equations(eq);
    eq.add(f_c == c * (s_rel - s_rel0));
    eq.add(f_d == d * v_rel);
    eq.add(f == f_c + f_d);
    eq.add(lossPower == f_d * v_rel);
  }

 private:
  model::Expr c, d, s_rel0, f_c, f_d, lossPower;
};

}  // namespace causeway::components::translational
