#pragma once
// Mechanics.Rotational.Components.Spring: linear 1D rotational spring (MSL 4.0).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  c        [N.m/rad] = 1e5   spring constant
//               phi_rel0 [rad]     = 0     unstretched spring angle
//   variables   phi_rel [rad], tau [N.m] (PartialCompliant)
//   equations   PartialCompliant, and  tau = c*(phi_rel - phi_rel0)
#include "domains/mechanics/rotational/PartialCompliant.hpp"

namespace causeway::components::rotational {

class Spring : public domains::rotational::PartialCompliant {
 public:
  Spring() {
    c = parameter("c", "N.m/rad", 1.0e5, "Spring constant");
    phi_rel0 = parameter("phi_rel0", "rad", 0.0, "Unstretched spring angle");
  }
  void equations(model::Equations& eq) const override {
    PartialCompliant::equations(eq);
    eq.add(tau == c * (phi_rel - phi_rel0));
  }

 private:
  model::Expr c, phi_rel0;
};

}  // namespace causeway::components::rotational
