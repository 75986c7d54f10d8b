#include "components/Mechanics/Translational/Components/SupportFriction.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

SupportFriction::SupportFriction()
    : f_pos(matrix_parameter("f_pos", "", {{0.0, 1.0}},
                             "Positive sliding friction characteristic [N] as function of v [m/s] "
                             "(v>=0)")),
      smoothness(
          rotational::smoothness_parameter(*this, "Smoothness of interpolation in f_pos table")),
      peak(parameter("peak", "", 1.0,
                     "Peak for maximum friction force at v==0 (f0_max = peak*f_pos[1,2])")),
      support_friction_(*this, flange_a, flange_b) {
  find_parameter("peak")->min = 1.0;
  s = variable("s", "m", {.description = "= flange_a.s - support.s"});
  f = variable("f", "N", {.description = "Friction force"});
  v = variable("v", "m/s", {.description = "Absolute velocity of flange_a and flange_b"});
  a = variable("a", "m/s2", {.description = "Absolute acceleration of flange_a and flange_b"});
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
}

void SupportFriction::configure(const model::ParameterEvaluator& value) {
  characteristic_.configure(f_pos, value, where(), rotational::smoothness_of(value, smoothness));
  support_friction_.configure(value);
}

void SupportFriction::equations(model::Equations& eq) const {
  const mechanics::FrictionModes& fr = support_friction_.modes();
  const int table = characteristic_.register_table(path() + ".f_pos");
  auto f_pos_at = [table](const model::Expr& x) { return symbolic::table_lookup(table, x); };
  eq.add(fr.tau0 == f_pos_at(0.0));
  eq.add(fr.tau0_max == peak * fr.tau0);
  eq.add(fr.free == 0.0);
  support_friction_.kinematics(eq, s, v, a, f);
  support_friction_.losses(eq, f, lossPower, f_pos_at(v), -f_pos_at(-v));
}

CAUSEWAY_COMPONENT(SupportFriction, "Mechanics.Translational.Components.SupportFriction",
                   "Coulomb friction in the support with stick/slip: f = f_pos(|v|) against "
                   "the motion, stuck until |f| > peak*f_pos(0)");

}  // namespace causeway::components::translational
