#pragma once
// Mechanics.Rotational.Interfaces: bases of two-flange elements (MSL 4.0).
//   PartialTwoFlanges                    flange_a (Flange_a), flange_b (Flange_b)
//   PartialCompliant                     phi_rel [rad] (start 0), tau [N.m]:
//                                          phi_rel = flange_b.phi - flange_a.phi
//                                          flange_b.tau = tau;  flange_a.tau = -tau
//   PartialCompliantWithRelativeStates   as PartialCompliant, with phi_rel and
//                                        w_rel = der(phi_rel) [rad/s] preferred states,
//                                        a_rel = der(w_rel) [rad/s2]
//                                        (phi_rel nominal 1e-4 rad, MSL's phi_nominal)
#include "core/model/component.hpp"
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::domains::rotational {

class PartialTwoFlanges : public model::Component {
 public:
  PartialTwoFlanges()
      : flange_a(connector<Flange_a>("flange_a")), flange_b(connector<Flange_b>("flange_b")) {}

 protected:
  Flange_a& flange_a;
  Flange_b& flange_b;
};

class PartialCompliant : public PartialTwoFlanges {
 public:
  PartialCompliant() {
    phi_rel = variable(
        "phi_rel", "rad",
        {.start = 0.0, .description = "Relative rotation angle (= flange_b.phi - flange_a.phi)"});
    tau = variable("tau", "N.m", {.description = "Torque between flanges (= flange_b.tau)"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(phi_rel == flange_b.phi - flange_a.phi);
    eq.add(flange_b.tau == tau);
    eq.add(flange_a.tau == -tau);
  }

 protected:
  model::Expr phi_rel, tau;
};

class PartialCompliantWithRelativeStates : public PartialTwoFlanges {
 public:
  PartialCompliantWithRelativeStates() {
    phi_rel = variable("phi_rel", "rad",
                       {.start = 0.0,
                        .nominal = 1e-4,
                        .state_select = model::StateSelect::Prefer,
                        .description = "Relative rotation angle (= flange_b.phi - flange_a.phi)"});
    w_rel = variable("w_rel", "rad/s",
                     {.start = 0.0,
                      .state_select = model::StateSelect::Prefer,
                      .description = "Relative angular velocity (= der(phi_rel))"});
    a_rel = variable("a_rel", "rad/s2",
                     {.start = 0.0, .description = "Relative angular acceleration (= der(w_rel))"});
    tau = variable("tau", "N.m", {.description = "Torque between flanges (= flange_b.tau)"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(phi_rel == flange_b.phi - flange_a.phi);
    eq.add(w_rel == der(phi_rel));
    eq.add(a_rel == der(w_rel));
    eq.add(flange_b.tau == tau);
    eq.add(flange_a.tau == -tau);
  }

 protected:
  model::Expr phi_rel, w_rel, a_rel, tau;
};

}  // namespace causeway::domains::rotational
