#pragma once
// Mechanics.Translational.Interfaces: bases of two-flange elements (MSL 4.0).
//   PartialTwoFlanges                    flange_a (Flange_a), flange_b (Flange_b)
//   PartialCompliant                     s_rel [m] (start 0), f [N]:
//                                          s_rel = flange_b.s - flange_a.s
//                                          flange_b.f = f;  flange_a.f = -f
//   PartialCompliantWithRelativeStates   as PartialCompliant, with s_rel and
//                                        v_rel = der(s_rel) [m/s] preferred states
//                                        (s_rel nominal 1e-4 m, MSL's s_nominal)
#include "core/model/component.hpp"
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::domains::translational {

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
    s_rel =
        variable("s_rel", "m",
                 {.start = 0.0, .description = "Relative distance (= flange_b.s - flange_a.s)"});
    f = variable("f", "N",
                 {.description = "Force between flanges (positive in direction of flange axis R)"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(s_rel == flange_b.s - flange_a.s);
    eq.add(flange_b.f == f);
    eq.add(flange_a.f == -f);
  }

 protected:
  model::Expr s_rel, f;
};

class PartialCompliantWithRelativeStates : public PartialTwoFlanges {
 public:
  PartialCompliantWithRelativeStates() {
    s_rel = variable("s_rel", "m",
                     {.start = 0.0,
                      .nominal = 1e-4,
                      .state_select = model::StateSelect::Prefer,
                      .description = "Relative distance (= flange_b.s - flange_a.s)"});
    v_rel = variable("v_rel", "m/s",
                     {.start = 0.0,
                      .state_select = model::StateSelect::Prefer,
                      .description = "Relative velocity (= der(s_rel))"});
    f = variable("f", "N", {.description = "Forces between flanges (= flange_b.f)"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(s_rel == flange_b.s - flange_a.s);
    eq.add(v_rel == der(s_rel));
    eq.add(flange_b.f == f);
    eq.add(flange_a.f == -f);
  }

 protected:
  model::Expr s_rel, v_rel, f;
};

}  // namespace causeway::domains::translational
