#pragma once
// Mechanics.Translational.Interfaces: bases of one-flange sources (MSL 4.0),
// in their useSupport = false form: the support is fixed at s = 0, so the
// support connector and its reaction force are absent.
//   PartialElementaryOneFlangeAndSupport2   flange (Flange_b);
//                                           s [m] = flange.s - s_support (s_support = 0)
//   PartialForce                            and f [N] = flange.f
#include "core/model/component.hpp"
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::domains::translational {

class PartialElementaryOneFlangeAndSupport2 : public model::Component {
 public:
  PartialElementaryOneFlangeAndSupport2() : flange(connector<Flange_b>("flange")) {
    s = variable("s", "m",
                 {.description = "Distance between flange and support (= flange.s - support.s)"});
  }
  void equations(model::Equations& eq) const override { eq.add(s == flange.s); }

 protected:
  Flange_b& flange;
  model::Expr s;
};

class PartialForce : public PartialElementaryOneFlangeAndSupport2 {
 public:
  PartialForce() {
    f = variable("f", "N", {.description = "Accelerating force acting at flange (= flange.f)"});
  }
  void equations(model::Equations& eq) const override {
    PartialElementaryOneFlangeAndSupport2::equations(eq);
    eq.add(f == flange.f);
  }

 protected:
  model::Expr f;
};

}  // namespace causeway::domains::translational
