#include "components/Mechanics/Rotational/Components/Clutch.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

Clutch::Clutch()
    : plates_(*this, "w_rel", "rad/s", "clutch is engaged if > 0"),
      modes_(*this, mechanics::FrictionDomain::rotational()),
      heat_port_(*this),
      relative_states_(mechanics::RelativeStates::rotational(*this)) {
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
}

void Clutch::configure(const model::ParameterEvaluator& value) {
  plates_.configure(value, where());
  heat_port_.configure(value);
  relative_states_.configure(*this, value);
}

void Clutch::equations(model::Equations& eq) const {
  PartialCompliantWithRelativeStates::equations(eq);
  const mechanics::FrictionModes& f = modes_;
  const int table = plates_.equations(eq, path());
  eq.add(f.w_relfric == w_rel);
  eq.add(f.a_relfric == a_rel);
  // MSL's table_signs: {1, 1}, {1, -1}, {1, 1} or {-1, -1} for w_rel and mu.
  const model::Expr sliding = plates_.pressed_plates(eq, table, f, w_rel, 1.0);
  eq.add(tau == f.friction(sliding, sliding, sliding, sliding));
  eq.add(lossPower == tau * f.w_relfric);
  heat_port_.equations(eq, lossPower);
  f.equations(eq);
}

CAUSEWAY_COMPONENT(Clutch, "Mechanics.Rotational.Components.Clutch",
                   "Clutch with stick/slip between its flanges: tau = cgeo*fn*mu_pos(|w_rel|) "
                   "against the slip, fn = fn_max*f_normalized, locked until |tau| > peak*tau0");

}  // namespace causeway::components::rotational
