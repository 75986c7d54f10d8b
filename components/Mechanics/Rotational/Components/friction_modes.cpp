#include "components/Mechanics/Rotational/Components/friction_modes.hpp"

namespace causeway::components::mechanics {

using symbolic::Expr;
using symbolic::Op;

namespace {

Expr logical_and(const Expr& a, const Expr& b) { return Expr::create(Op::And, {a, b}); }
Expr logical_or(const Expr& a, const Expr& b) { return Expr::create(Op::Or, {a, b}); }
Expr logical_not(const Expr& a) { return Expr::create(Op::Not, {a}); }
Expr equal(const Expr& a, double b) { return Expr::create(Op::Eq, {a, Expr(b)}); }
Expr guarded(const Expr& e, const std::optional<Expr>& guard) {
  return guard ? logical_and(e, *guard) : e;
}

model::Variable& boolean(model::Component& owner, const std::string& name,
                         const std::string& description) {
  model::Variable& v = owner.add_variable(name, "", {.start = 0.0, .description = description});
  v.variability = model::Variability::Discrete;
  v.kind = model::ValueKind::Boolean;
  return v;
}

}  // namespace

FrictionDomain FrictionDomain::rotational() {
  return {.speed = "w_relfric",
          .speed_unit = "rad/s",
          .acceleration_unit = "rad/s2",
          .force = "tau0",
          .force_unit = "N.m",
          .small = "w_small",
          .small_default = 1e10,
          .small_description =
              "Relative angular velocity near to zero if jumps due to a reinit(..) of the "
              "velocity can occur (set to low value only if such impulses can occur)",
          .force_word = "torque"};
}

FrictionDomain FrictionDomain::translational() {
  return {.speed = "v_relfric",
          .speed_unit = "m/s",
          .acceleration_unit = "m/s2",
          .force = "f0",
          .force_unit = "N",
          .small = "v_small",
          .small_default = 1e-3,
          .small_description = "Relative velocity near to zero (see model info text)",
          .force_word = "force"};
}

FrictionModes::FrictionModes(model::Component& owner, const FrictionDomain& d) {
  const std::string& w = d.speed;
  w_small =
      owner.add_parameter(d.small, d.speed_unit, Expr(d.small_default), d.small_description).expr();
  w_relfric = owner
                  .add_variable(w, d.speed_unit,
                                {.description = "Relative velocity between frictional surfaces"})
                  .expr();
  a_relfric =
      owner
          .add_variable("a_relfric", d.acceleration_unit,
                        {.description = "Relative acceleration between frictional surfaces"})
          .expr();
  tau0 = owner
             .add_variable(d.force, d.force_unit,
                           {.description = "Friction " + d.force_word + " for " + w +
                                           "=0 and forward sliding"})
             .expr();
  tau0_max = owner
                 .add_variable(d.force + "_max", d.force_unit,
                               {.description = "Maximum friction " + d.force_word + " for " + w +
                                               "=0 and locked"})
                 .expr();
  free = boolean(owner, "free", "= true, if frictional element is not active").expr();
  sa = owner
           .add_variable("sa", "1",
                         {.description = "Path parameter of friction characteristic " +
                                         d.force_word + " = f(a_relfric)"})
           .expr();
  model::Variable& forward =
      boolean(owner, "startForward", "= true, if " + w + "=0 and start of forward sliding");
  forward.fixed = true;
  startForward = forward.expr();
  model::Variable& backward =
      boolean(owner, "startBackward", "= true, if " + w + "=0 and start of backward sliding");
  backward.fixed = true;
  startBackward = backward.expr();
  locked = boolean(owner, "locked", "= true, if " + w + "=0 and not sliding").expr();
  model::Variable& m = owner.add_variable(
      "mode", "",
      {.start = kModeUnknown,
       .fixed = true,
       .description = "Mode of friction (-1: backward sliding, 0: stuck, 1: forward sliding, "
                      "2: inactive, 3: unknown)"});
  m.variability = model::Variability::Discrete;
  m.kind = model::ValueKind::Integer;
  mode = m.expr();
}

void FrictionModes::equations(model::Equations& eq, const std::optional<Expr>& allow_forward,
                              const std::optional<Expr>& allow_backward) const {
  using symbolic::greater;
  using symbolic::if_then_else;
  using symbolic::less;
  const Expr was = pre(mode);
  const Expr was_stuck = equal(was, kModeStuck), was_forward = equal(was, kModeForward);
  const Expr was_backward = equal(was, kModeBackward), was_free = equal(was, kModeFree);
  const Expr initial = Expr::create(Op::Initial, {});

  const Expr break_forward =
      logical_or(greater(sa, tau0_max), logical_and(pre(startForward), greater(sa, tau0)));
  eq.add(startForward ==
         logical_or(logical_or(logical_and(was_stuck, guarded(break_forward, allow_forward)),
                               logical_and(was_backward, greater(w_relfric, w_small))),
                    logical_and(initial, greater(w_relfric, 0.0))));
  const Expr break_backward =
      logical_or(less(sa, -tau0_max), logical_and(pre(startBackward), less(sa, -tau0)));
  eq.add(startBackward ==
         logical_or(logical_or(logical_and(was_stuck, guarded(break_backward, allow_backward)),
                               logical_and(was_forward, less(w_relfric, -w_small))),
                    logical_and(initial, less(w_relfric, 0.0))));
  eq.add(locked == logical_and(logical_not(free),
                               logical_not(logical_or(logical_or(was_forward, startForward),
                                                      logical_or(was_backward, startBackward)))));

  eq.add(
      a_relfric ==
      if_then_else(locked, Expr(0.0),
                   if_then_else(free, sa,
                                if_then_else(startForward, sa - tau0_max,
                                             if_then_else(startBackward, sa + tau0_max,
                                                          if_then_else(was_forward, sa - tau0_max,
                                                                       sa + tau0_max))))));

  const Expr may_forward = logical_or(logical_or(was_forward, was_free), startForward);
  const Expr may_backward = logical_or(logical_or(was_backward, was_free), startBackward);
  eq.add(mode ==
         if_then_else(
             free, Expr(kModeFree),
             if_then_else(guarded(logical_and(may_forward, greater(w_relfric, 0.0)), allow_forward),
                          Expr(kModeForward),
                          if_then_else(guarded(logical_and(may_backward, less(w_relfric, 0.0)),
                                               allow_backward),
                                       Expr(kModeBackward), Expr(kModeStuck)))));
}

Expr FrictionModes::friction(const Expr& start_forward, const Expr& start_backward,
                             const Expr& forward, const Expr& backward) const {
  using symbolic::if_then_else;
  return if_then_else(
      locked, sa,
      if_then_else(free, Expr(0.0),
                   if_then_else(startForward, start_forward,
                                if_then_else(startBackward, start_backward,
                                             if_then_else(equal(pre(mode), kModeForward), forward,
                                                          backward)))));
}

}  // namespace causeway::components::mechanics
