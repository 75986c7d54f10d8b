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
  const int table = plates_.equations(eq, path());
  housing_.kinematics(eq, s, v, a, f);
  // MSL's table_signs: {1, 1} starting or sliding forward, else {-1, -1}.
  const model::Expr sliding = plates_.pressed_plates(eq, table, housing_.modes(), v, -1.0);
  housing_.losses(eq, f, lossPower, sliding, sliding);
}

CAUSEWAY_COMPONENT(Brake, "Mechanics.Translational.Components.Brake",
                   "Brake with stick/slip: f = cgeo*fn*mu_pos(|v|) against the motion, "
                   "fn = fn_max*f_normalized, stuck until |f| > peak*f0");

}  // namespace causeway::components::translational
