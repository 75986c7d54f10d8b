#pragma once
// Mechanics.Rotational.Components.Damper: linear 1D rotational damper
// (MSL 4.0, with the conditional heat port off).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  d [N.m.s/rad] = 0   damping constant
//   variables   phi_rel [rad], w_rel [rad/s], a_rel [rad/s2], tau [N.m]
//               (PartialCompliantWithRelativeStates); lossPower [W]
//   equations   PartialCompliantWithRelativeStates, and
//               tau = d*w_rel;  lossPower = tau*w_rel
#include "domains/mechanics/rotational/PartialCompliant.hpp"

namespace causeway::components::rotational {

class Damper : public domains::rotational::PartialCompliantWithRelativeStates {
 public:
  Damper() {
    d = parameter("d", "N.m.s/rad", 0.0, "Damping constant");
    lossPower = variable("lossPower", "W",
                         {.description = "Loss power leaving component via heatPort "
                                         "(> 0, if heat is flowing out of component)"});
  }
  void equations(model::Equations& eq) const override {
    PartialCompliantWithRelativeStates::equations(eq);
    eq.add(tau == d * w_rel);
    eq.add(lossPower == tau * w_rel);
  }

 private:
  model::Expr d, lossPower;
};

}  // namespace causeway::components::rotational
