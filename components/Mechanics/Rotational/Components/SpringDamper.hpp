#pragma once
// Mechanics.Rotational.Components.SpringDamper: linear 1D rotational spring
// and damper in parallel (MSL 4.0, with the conditional heat port off).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  c        [N.m/rad]   = 1e5   spring constant
//               d        [N.m.s/rad] = 0     damping constant
//               phi_rel0 [rad]       = 0     unstretched spring angle
//   variables   phi_rel, w_rel, a_rel, tau (PartialCompliantWithRelativeStates);
//               tau_c [N.m], tau_d [N.m]; lossPower [W]
//   equations   PartialCompliantWithRelativeStates, and
//               tau_c = c*(phi_rel - phi_rel0);  tau_d = d*w_rel;  tau = tau_c + tau_d;
//               lossPower = tau_d*w_rel
#include "domains/mechanics/rotational/PartialCompliant.hpp"

namespace causeway::components::rotational {

class SpringDamper : public domains::rotational::PartialCompliantWithRelativeStates {
 public:
  SpringDamper() {
    c = parameter("c", "N.m/rad", 1.0e5, "Spring constant");
    d = parameter("d", "N.m.s/rad", 0.0, "Damping constant");
    phi_rel0 = parameter("phi_rel0", "rad", 0.0, "Unstretched spring angle");
    tau_c = variable("tau_c", "N.m", {.description = "Spring torque"});
    tau_d = variable("tau_d", "N.m", {.description = "Damping torque"});
    lossPower = variable("lossPower", "W",
                         {.description = "Loss power leaving component via heatPort "
                                         "(> 0, if heat is flowing out of component)"});
  }
  void equations(model::Equations& eq) const override {
    PartialCompliantWithRelativeStates::equations(eq);
    eq.add(tau_c == c * (phi_rel - phi_rel0));
    eq.add(tau_d == d * w_rel);
    eq.add(tau == tau_c + tau_d);
    eq.add(lossPower == tau_d * w_rel);
  }

 private:
  model::Expr c, d, phi_rel0, tau_c, tau_d, lossPower;
};

}  // namespace causeway::components::rotational
