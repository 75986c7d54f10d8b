#include "components/Mechanics/Translational/Components/Brake.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

Brake::Brake()
    : plates_(*this, "v", "m/s", "brake is active if > 0"), housing_(*this, flange_a, flange_b) {
  s = variable("s", "m", {.description = "Absolute position of flange_a and of flange_b"});
  f = variable("f", "N", {.description = "Brake friction force"});
  v = variable("v", "m/s", {.description = "Absolute velocity of flange_a and flange_b"});
  a = variable("a", "m/s2", {.description = "Absolute acceleration of flange_a and flange_b"});
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
}

void Brake::configure(const model::ParameterEvaluator& value) {
  plates_.configure(value, where());
  housing_.configure(value);
}

void Brake::equations(model::Equations& eq) const {
  const mechanics::FrictionModes& fr = housing_.modes();
  const mechanics::NormalForceFriction& p = plates_;
  const int table = p.equations(eq, path());
  housing_.kinematics(eq, s, v, a, f);
  eq.add(p.fn == p.fn_max * p.f_normalized);
  eq.add(fr.tau0 == p.mu0 * p.cgeo * p.fn);
  eq.add(fr.tau0_max == p.peak * fr.tau0);
  eq.add(fr.free == less_equal(p.fn, 0.0));
  // MSL's table_signs: {1, 1} starting or sliding forward, else {-1, -1}.
  eq.add(p.mu == mechanics::NormalForceFriction::sliding_mu(table, fr, v, -1.0));
  const model::Expr sliding = p.mu * p.cgeo * p.fn;
  housing_.losses(eq, f, lossPower, sliding, sliding);
}

CAUSEWAY_COMPONENT(Brake, "Mechanics.Translational.Components.Brake",
                   "Brake with stick/slip: f = cgeo*fn*mu_pos(|v|) against the motion, "
                   "fn = fn_max*f_normalized, stuck until |f| > peak*f0");

}  // namespace causeway::components::translational
