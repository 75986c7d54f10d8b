#pragma once
// Mechanics.Translational.Sources.ConstantForce: constant force, not dependent
// on speed (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b)
//   parameters  f_constant [N] = 1   nominal force (if negative, force is acting
//                                    as load); MSL gives no default
//   variables   s [m], f [N] = flange.f (PartialForce)
//   equations   PartialForce, and  f = -f_constant
#include "domains/mechanics/translational/PartialForce.hpp"

namespace causeway::components::translational {

class ConstantForce : public domains::translational::PartialForce {
 public:
  ConstantForce() {
    f_constant =
        parameter("f_constant", "N", 1.0, "Nominal force (if negative, force is acting as load)");
  }
  void equations(model::Equations& eq) const override {
    PartialForce::equations(eq);
    eq.add(f == -f_constant);
  }

 private:
  model::Expr f_constant;
};

}  // namespace causeway::components::translational
