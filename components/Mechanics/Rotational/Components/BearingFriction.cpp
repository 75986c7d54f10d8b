#include "components/Mechanics/Rotational/Components/BearingFriction.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

BearingFriction::BearingFriction()
    : tau_pos(matrix_parameter("tau_pos", "", {{0.0, 1.0}},
                               "[w,tau] Positive sliding friction characteristic (w>=0)")),
      smoothness(smoothness_parameter(*this, "Smoothness of interpolation in tau_pos table")),
      peak(parameter("peak", "", 1.0,
                     "Peak for maximum friction torque at w==0 (tau0_max = peak*tau_pos(0))")),
      shaft_(*this, flange_a, flange_b) {
  phi = variable("phi", "rad",
                 {.description = "Angle between shaft flanges (flange_a, flange_b) and support"});
  tau = variable("tau", "N.m", {.description = "Friction torque"});
  w = variable("w", "rad/s", {.description = "Absolute angular velocity of flange_a and flange_b"});
  a = variable("a", "rad/s2",
               {.description = "Absolute angular acceleration of flange_a and flange_b"});
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
}

void BearingFriction::configure(const model::ParameterEvaluator& value) {
  characteristic_.configure(tau_pos, value, where(), smoothness_of(value, smoothness));
  shaft_.configure(value);
}

void BearingFriction::equations(model::Equations& eq) const {
  const mechanics::FrictionModes& f = shaft_.modes();
  const int table = characteristic_.register_table(path() + ".tau_pos");
  auto tau_pos_at = [table](const model::Expr& w) { return symbolic::table_lookup(table, w); };
  eq.add(f.tau0 == tau_pos_at(0.0));
  eq.add(f.tau0_max == peak * f.tau0);
  eq.add(f.free == 0.0);
  shaft_.kinematics(eq, phi, w, a, tau);
  const model::Expr forward = tau_pos_at(w);     // tau_pos(w)
  const model::Expr backward = -tau_pos_at(-w);  // -tau_pos(-w)
  shaft_.losses(eq, tau, lossPower, forward, backward);
}

CAUSEWAY_COMPONENT(BearingFriction, "Mechanics.Rotational.Components.BearingFriction",
                   "Coulomb friction in bearings with stick/slip: tau = tau_pos(|w|) against "
                   "the motion, stuck until |tau| > peak*tau_pos(0)");

}  // namespace causeway::components::rotational
