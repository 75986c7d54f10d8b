#include "components/Mechanics/Rotational/Components/OneWayClutch.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::rotational {

using symbolic::Expr;
using symbolic::Op;

namespace {

constexpr double kEps0 = 1.0e-4;  // MSL's eps0: relative hysteresis epsilon

Expr boolean(model::Component& owner, const std::string& name, const std::string& description) {
  model::Variable& v = owner.add_variable(name, "", {.start = 0.0, .description = description});
  v.variability = model::Variability::Discrete;
  v.kind = model::ValueKind::Boolean;
  return v.expr();
}

}  // namespace

OneWayClutch::OneWayClutch()
    : plates_(*this, "w_rel", "rad/s", "clutch is engaged if > 0"),
      w_small(parameter("w_small", "rad/s", 1e10,
                        "Relative angular velocity near to zero if jumps due to a reinit(..) of "
                        "the velocity can occur (set to low value only if such impulses can "
                        "occur)")),
      heat_port_(*this),
      relative_states_(mechanics::RelativeStates::rotational(*this)) {
  lossPower = variable("lossPower", "W",
                       {.description = "Loss power leaving component via heatPort "
                                       "(> 0, if heat is flowing out of component)"});
  u = variable("u", "", {.description = "Normalized force input signal (0..1)"});
  startForward = boolean(*this, "startForward",
                         "= true, if w_rel=0 and start of forward sliding or w_rel > w_small");
  locked = boolean(*this, "locked", "= true, if w_rel=0 and not sliding");
  stuck = boolean(*this, "stuck", "w_rel=0 (locked or start forward sliding)");
  tau0 = variable("tau0", "N.m", {.description = "Friction torque for w=0 and sliding"});
  tau0_max =
      variable("tau0_max", "N.m", {.description = "Maximum friction torque for w=0 and locked"});
  free = boolean(*this, "free", "= true, if frictional element is not active");
  sa = variable("sa", "1",
                {.description = "Path parameter of tau = f(a_rel) Friction characteristic"});
}

void OneWayClutch::configure(const model::ParameterEvaluator& value) {
  plates_.configure(value, where());
  heat_port_.configure(value);
  relative_states_.configure(*this, value);
}

void OneWayClutch::equations(model::Equations& eq) const {
  using symbolic::if_then_else;
  auto both = [](const Expr& a, const Expr& b) { return Expr::create(Op::And, {a, b}); };
  auto either = [](const Expr& a, const Expr& b) { return Expr::create(Op::Or, {a, b}); };
  PartialCompliantWithRelativeStates::equations(eq);
  const mechanics::NormalForceFriction& p = plates_;
  const int table = p.equations(eq, path());
  eq.add(u == p.f_normalized);
  eq.add(free == less_equal(u, 0.0));
  eq.add(p.fn == if_then_else(free, Expr(0.0), p.fn_max * u));
  eq.add(tau0 == p.mu0 * p.cgeo * p.fn);
  const Expr tau0_max_low = kEps0 * p.mu0 * p.cgeo * p.fn_max;
  const Expr peak2 = max(p.peak, Expr(1.0 + kEps0));
  eq.add(tau0_max == if_then_else(free, tau0_max_low, peak2 * tau0));
  const Expr initial = Expr::create(Op::Initial, {});
  eq.add(startForward ==
         either(both(pre(stuck), either(either(greater(sa, tau0_max),
                                               both(pre(startForward), greater(sa, tau0))),
                                        greater(w_rel, w_small))),
                both(initial, greater(w_rel, 0.0))));
  eq.add(locked == both(pre(stuck), Expr::create(Op::Not, {startForward})));
  eq.add(p.mu == mechanics::NormalForceFriction::mu_pos_at(table, w_rel));
  eq.add(a_rel == if_then_else(locked, Expr(0.0), sa - tau0));
  eq.add(tau == if_then_else(locked, sa, if_then_else(free, Expr(0.0), p.mu * p.cgeo * p.fn)));
  eq.add(stuck == either(locked, less_equal(w_rel, 0.0)));
  eq.add(lossPower == if_then_else(stuck, Expr(0.0), tau * w_rel));
  heat_port_.equations(eq, lossPower);
}

CAUSEWAY_COMPONENT(OneWayClutch, "Mechanics.Rotational.Components.OneWayClutch",
                   "Freewheel in parallel with a clutch: w_rel >= 0; locked while the torque "
                   "pushes w_rel negative or stays below peak*tau0, else tau = "
                   "cgeo*fn*mu_pos(w_rel)");

}  // namespace causeway::components::rotational
