#pragma once
// Mechanics.Translational.Components.Damper: linear 1D translational damper
// (MSL 4.0, with the conditional heat port off).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  d [N.s/m] = 0   damping constant
//   variables   s_rel [m], v_rel [m/s], f [N] (PartialCompliantWithRelativeStates);
//               lossPower [W]
//   equations   PartialCompliantWithRelativeStates, and
//               f = d*v_rel;  lossPower = f*v_rel
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::components::translational {

class Damper : public domains::translational::PartialCompliantWithRelativeStates {
 public:
  Damper() {
    d = parameter("d", "N.s/m", 0.0, "Damping constant");
    lossPower = variable("lossPower", "W",
                         {.description = "Loss power leaving component via heatPort "
                                         "(> 0, if heat is flowing out of component)"});
  }
  void equations(model::Equations& eq) const override {
    PartialCompliantWithRelativeStates::equations(eq);
    eq.add(f == d * v_rel);
    eq.add(lossPower == f * v_rel);
  }

 private:
  model::Expr d, lossPower;
};

}  // namespace causeway::components::translational
