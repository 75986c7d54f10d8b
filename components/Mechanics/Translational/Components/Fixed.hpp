#pragma once
// Mechanics.Translational.Components.Fixed: fixed flange (MSL 4.0).
//   connectors  flange (Flange_b)
//   parameters  s0 [m] = 0   fixed offset position of housing
//   equations   flange.s = s0
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::components::translational {

class Fixed : public model::Component {
 public:
  Fixed() : flange(connector<domains::translational::Flange_b>("flange")) {
    s0 = parameter("s0", "m", 0.0, "Fixed offset position of housing");
  }
  void equations(model::Equations& eq) const override { eq.add(flange.s == s0); }

 private:
  domains::translational::Flange_b& flange;
  model::Expr s0;
};

}  // namespace causeway::components::translational
