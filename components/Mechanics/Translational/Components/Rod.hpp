#pragma once
// Mechanics.Translational.Components.Rod: rod without inertia (MSL 4.0).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  L [m] = 0   length of component (PartialRigid)
//   variables   s [m] centre position (PartialRigid)
//   equations   PartialRigid, and  0 = flange_a.f + flange_b.f
#include "domains/mechanics/translational/PartialRigid.hpp"

namespace causeway::components::translational {

class Rod : public domains::translational::PartialRigid {
 public:
  void equations(model::Equations& eq) const override {
    PartialRigid::equations(eq);
    eq.add(0.0 == flange_a.f + flange_b.f);
  }
};

}  // namespace causeway::components::translational
