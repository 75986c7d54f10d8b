#pragma once
// Mechanics.Rotational.Components.Fixed: flange fixed in housing at a given
// angle (MSL 4.0).
//   connectors  flange (Flange_b)
//   parameters  phi0 [rad] = 0   fixed offset angle of housing
//   equations   flange.phi = phi0
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::components::rotational {

class Fixed : public model::Component {
 public:
  Fixed() : flange(connector<domains::rotational::Flange_b>("flange")) {
    phi0 = parameter("phi0", "rad", 0.0, "Fixed offset angle of housing");
  }
  void equations(model::Equations& eq) const override { eq.add(flange.phi == phi0); }

 private:
  domains::rotational::Flange_b& flange;
  model::Expr phi0;
};

}  // namespace causeway::components::rotational
