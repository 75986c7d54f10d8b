#include "components/Mechanics/Rotational/Components/Brake.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

Brake::Brake()
    : plates_(*this, "w", "rad/s", "brake is active if > 0"), shaft_(*this, flange_a, flange_b) {
  phi = variable("phi", "rad",
                 {.description = "Angle between shaft flanges (flange_a, flange_b) and support"});
  tau = variable("tau", "N.m", {.description = "Brake friction torque"});
  w = variable("w", "rad/s", {.description = "Absolute angular velocity of flange_a and flange_b"});
  a = variable("a", "rad/s2",
               {.description = "Absolute angular acceleration of flange_a and flange_b"});
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
}

void Brake::configure(const model::ParameterEvaluator& value) {
  plates_.configure(value, where());
  shaft_.configure(value);
}

void Brake::equations(model::Equations& eq) const {
  const mechanics::FrictionModes& f = shaft_.modes();
  const mechanics::NormalForceFriction& p = plates_;
  const int table = p.equations(eq, path());
  shaft_.kinematics(eq, phi, w, a, tau);
  eq.add(p.fn == p.fn_max * p.f_normalized);
  eq.add(f.tau0 == p.mu0 * p.cgeo * p.fn);
  eq.add(f.tau0_max == p.peak * f.tau0);
  eq.add(f.free == less_equal(p.fn, 0.0));
  // MSL's table_signs: {1, 1} starting or sliding forward, else {-1, -1}.
  eq.add(p.mu == mechanics::NormalForceFriction::sliding_mu(table, f, w, -1.0));
  const model::Expr sliding = p.mu * p.cgeo * p.fn;
  shaft_.losses(eq, tau, lossPower, sliding, sliding);
}

CAUSEWAY_COMPONENT(Brake, "Mechanics.Rotational.Components.Brake",
                   "Brake with stick/slip: tau = cgeo*fn*mu_pos(|w|) against the motion, "
                   "fn = fn_max*f_normalized, stuck until |tau| > peak*tau0");

}  // namespace causeway::components::rotational
