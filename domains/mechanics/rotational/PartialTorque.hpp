#pragma once
// Mechanics.Rotational.Interfaces: bases of one-flange sources (MSL 4.0), in
// their useSupport = false form: the support is fixed at phi = 0, so the
// support connector and its reaction torque are absent.
//   PartialElementaryOneFlangeAndSupport2   flange (Flange_b)
//   PartialTorque                           and phi [rad] = flange.phi - phi_support
//                                           (phi_support = 0)
#include "core/model/component.hpp"
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::domains::rotational {

class PartialElementaryOneFlangeAndSupport2 : public model::Component {
 public:
  PartialElementaryOneFlangeAndSupport2() : flange(connector<Flange_b>("flange")) {}

 protected:
  Flange_b& flange;
};

class PartialTorque : public PartialElementaryOneFlangeAndSupport2 {
 public:
  PartialTorque() {
    phi = variable(
        "phi", "rad",
        {.description = "Angle of flange with respect to support (= flange.phi - support.phi)"});
  }
  void equations(model::Equations& eq) const override { eq.add(phi == flange.phi); }

 protected:
  model::Expr phi;
};

}  // namespace causeway::domains::rotational
