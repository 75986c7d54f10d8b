#pragma once
// Mechanics.Translational.Interfaces.PartialRigid: a rigid body of length L
// between its two flanges (MSL 4.0).
//   connectors  flange_a, flange_b (PartialTwoFlanges)
//   parameters  L [m] = 0   length, from flange_a to flange_b (= flange_b.s - flange_a.s)
//   variables   s [m]       absolute position of the centre (= flange_a.s + L/2)
//   equations   flange_a.s = s - L/2;  flange_b.s = s + L/2
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::domains::translational {

class PartialRigid : public PartialTwoFlanges {
 public:
  PartialRigid() {
    L = parameter(
        "L", "m", 0.0,
        "Length of component, from left flange to right flange (= flange_b.s - flange_a.s)");
    s = variable("s", "m",
                 {.description = "Absolute position of center of component "
                                 "(s = flange_a.s + L/2 = flange_b.s - L/2)"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(flange_a.s == s - L / 2.0);
    eq.add(flange_b.s == s + L / 2.0);
  }

 protected:
  model::Expr L, s;
};

}  // namespace causeway::domains::translational
