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
  const int table = plates_.equations(eq, path());
  shaft_.kinematics(eq, phi, w, a, tau);
  // MSL's table_signs: {1, 1} starting or sliding forward, else {-1, -1}.
  const model::Expr sliding = plates_.pressed_plates(eq, table, shaft_.modes(), w, -1.0);
  shaft_.losses(eq, tau, lossPower, sliding, sliding);
}

CAUSEWAY_COMPONENT(Brake, "Mechanics.Rotational.Components.Brake",
                   "Brake with stick/slip: tau = cgeo*fn*mu_pos(|w|) against the motion, "
                   "fn = fn_max*f_normalized, stuck until |tau| > peak*tau0");

}  // namespace causeway::components::rotational
