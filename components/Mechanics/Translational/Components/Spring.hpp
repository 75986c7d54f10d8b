#pragma once
// Mechanics.Translational.Components.Spring: linear 1D translational spring (MSL 4.0).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  c      [N/m] = 1   spring constant
//               s_rel0 [m]   = 0   unstretched spring length
//   variables   s_rel [m], f [N] (PartialCompliant)
//   equations   PartialCompliant, and  f = c*(s_rel - s_rel0)
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::components::translational {

class Spring : public domains::translational::PartialCompliant {
 public:
  Spring() {
    c = parameter("c", "N/m", 1.0, "Spring constant");
    s_rel0 = parameter("s_rel0", "m", 0.0, "Unstretched spring length");
  }
  void equations(model::Equations& eq) const override {
    PartialCompliant::equations(eq);
    eq.add(f == c * (s_rel - s_rel0));
  }

 private:
  model::Expr c, s_rel0;
};

}  // namespace causeway::components::translational
