#pragma once
// Mechanics.Rotational.Components.IdealRollingWheel: simple 1-dim. model of an
// ideal rolling wheel without inertia (MSL 4.0, useSupportR = useSupportT = false).
//   connectors  flangeR (rotational Flange_a), flangeT (translational Flange_b)
//   parameters  radius [m] = 0.3   radius of wheel
//   equations   flangeR.phi*radius = flangeT.s;  0 = radius*flangeT.f + flangeR.tau
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class IdealRollingWheel : public domains::rotational::PartialElementaryRotationalToTranslational {
 public:
  IdealRollingWheel() { radius = parameter("radius", "m", 0.3, "Radius of wheel"); }
  void equations(model::Equations& eq) const override {
    eq.add(flangeR.phi * radius == flangeT.s);
    eq.add(0.0 == radius * flangeT.f + flangeR.tau);
  }

 private:
  model::Expr radius;
};

}  // namespace causeway::components::rotational
