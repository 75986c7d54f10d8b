#pragma once
// Mechanics.Rotational.Components.IdealGearR2T: gearbox transforming rotational
// into translational motion (MSL 4.0, useSupportR = useSupportT = false).
//   connectors  flangeR (rotational Flange_a), flangeT (translational Flange_b)
//   parameters  ratio [rad/m] = 1   transmission ratio (flangeR.phi/flangeT.s)
//   equations   flangeR.phi = ratio*flangeT.s;  0 = ratio*flangeR.tau + flangeT.f
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class IdealGearR2T : public domains::rotational::PartialElementaryRotationalToTranslational {
 public:
  IdealGearR2T() {
    ratio = parameter("ratio", "rad/m", 1.0, "Transmission ratio (flange_a.phi/flange_b.s)");
  }
  void equations(model::Equations& eq) const override {
    eq.add(flangeR.phi == ratio * flangeT.s);
    eq.add(0.0 == ratio * flangeR.tau + flangeT.f);
  }

 private:
  model::Expr ratio;
};

}  // namespace causeway::components::rotational
