#pragma once
// Mechanics.Translational.Sources.Force: external force acting on a flange,
// given by an input signal (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b); f (Blocks.Interfaces.RealInput) [N]
//   variables   s [m] = flange.s (PartialElementaryOneFlangeAndSupport2)
//   equations   s = flange.s;  flange.f = -f
// A positive f accelerates the flange in the positive direction.
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialForce.hpp"

namespace causeway::components::translational {

class Force : public domains::translational::PartialElementaryOneFlangeAndSupport2 {
 public:
  Force() {
    f = domains::mechanics::describe_signal(connector<domains::blocks::RealInput>("f"), "N",
                                            "Driving force as input signal");
  }
  void equations(model::Equations& eq) const override {
    PartialElementaryOneFlangeAndSupport2::equations(eq);
    eq.add(flange.f == -f);
  }

 private:
  model::Expr f;
};

}  // namespace causeway::components::translational
