#pragma once
// Mechanics.Rotational.Components.IdealGear: ideal gear without inertia
// (MSL 4.0, useSupport = false: the housing is fixed).
//   connectors  flange_a (Flange_a), flange_b (Flange_b)
//   parameters  ratio = 1   transmission ratio (flange_a.phi/flange_b.phi)
//   variables   phi_a [rad] = flange_a.phi, phi_b [rad] = flange_b.phi
//   equations   phi_a = flange_a.phi;  phi_b = flange_b.phi;
//               phi_a = ratio*phi_b;  0 = ratio*flange_a.tau + flange_b.tau
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class IdealGear : public domains::rotational::PartialElementaryTwoFlangesAndSupport2 {
 public:
  IdealGear() {
    ratio = parameter("ratio", "", 1.0, "Transmission ratio (flange_a.phi/flange_b.phi)");
    phi_a =
        variable("phi_a", "rad", {.description = "Angle between left shaft flange and support"});
    phi_b =
        variable("phi_b", "rad", {.description = "Angle between right shaft flange and support"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(phi_a == flange_a.phi);
    eq.add(phi_b == flange_b.phi);
    eq.add(phi_a == ratio * phi_b);
    eq.add(0.0 == ratio * flange_a.tau + flange_b.tau);
  }

 private:
  model::Expr ratio, phi_a, phi_b;
};

}  // namespace causeway::components::rotational
