#include "components/Mechanics/Common/normal_force_friction.hpp"

#include <memory>

#include "core/symbolic/interpolation.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::mechanics {

namespace {

model::Expr bounded_parameter(model::Component& owner, const std::string& name,
                              const std::string& unit, double value, double min,
                              const std::string& description) {
  model::Parameter& p = owner.add_parameter(name, unit, model::Expr(value), description);
  p.min = min;
  return p.expr();
}

}  // namespace

NormalForceFriction::NormalForceFriction(model::Component& owner, const std::string& speed,
                                         const std::string& unit, const std::string& engaged)
    : mu_pos_(owner.add_array("mu_pos", "",
                              "Positive sliding friction coefficient [-] as function of " + speed +
                                  " [" + unit + "] (" + speed + ">=0)")) {
  mu_pos_.assign_matrix(1, 2, {model::Expr(0.0), model::Expr(0.5)});
  smoothness =
      rotational::smoothness_parameter(owner, "Smoothness of table interpolation in mu_pos");
  const std::string w = speed == "w_rel" ? "w" : speed;
  peak = bounded_parameter(
      owner, "peak", "", 1.0, 1.0,
      "Peak for maximum value of mu at " + w + "==0 (mu0_max = peak*mu_pos[1,2])");
  cgeo = bounded_parameter(owner, "cgeo", "", 1.0, 0.0,
                           "Geometry constant containing friction distribution assumption");
  fn_max = bounded_parameter(owner, "fn_max", "N", 1.0, 0.0, "Maximum normal force");
  mu = owner.add_variable("mu", "", {.description = "Friction coefficient"}).expr();
  fn = owner.add_variable("fn", "N", {.description = "Normal force (fn=fn_max*f_normalized)"})
           .expr();
  mu0 =
      owner
          .add_variable("mu0", "",
                        {.description = "Friction coefficient for " + w + "=0 and forward sliding"})
          .expr();
  auto& input = static_cast<domains::blocks::RealInput&>(
      owner.add_child("f_normalized", std::make_unique<domains::blocks::RealInput>()));
  f_normalized = domains::mechanics::describe_signal(
      input, "",
      "Normalized force signal 0..1 (normal force = fn_max*f_normalized; " + engaged + ")");
}

void NormalForceFriction::configure(const model::ParameterEvaluator& value,
                                    const SourceLocation& where) {
  characteristic_.configure(mu_pos_, value, where, rotational::smoothness_of(value, smoothness));
}

int NormalForceFriction::equations(model::Equations& eq, const std::string& path) const {
  const int table = characteristic_.register_table(path + ".mu_pos");
  eq.add(mu0 == mu_pos_at(table, model::Expr(0.0)));
  return table;
}

model::Expr NormalForceFriction::mu_pos_at(int table, const model::Expr& x) {
  return symbolic::table_lookup(table, x);
}

}  // namespace causeway::components::mechanics

namespace causeway::components::mechanics {

model::Expr NormalForceFriction::sliding_mu(int table, const FrictionModes& modes,
                                            const model::Expr& w, double start_backward_sign) {
  using symbolic::if_then_else;
  const model::Expr was_forward =
      symbolic::Expr::create(symbolic::Op::Eq, {pre(modes.mode), model::Expr(kModeForward)});
  const model::Expr forward = mu_pos_at(table, w), backward = -mu_pos_at(table, -w);
  return if_then_else(modes.startForward, forward,
                      if_then_else(modes.startBackward, -mu_pos_at(table, start_backward_sign * w),
                                   if_then_else(was_forward, forward, backward)));
}

model::Expr NormalForceFriction::pressed_plates(model::Equations& eq, int table, const FrictionModes& modes,
                                                const model::Expr& w, double start_backward_sign) const {
  eq.add(fn == fn_max * f_normalized);
  eq.add(modes.tau0 == mu0 * cgeo * fn);
  eq.add(modes.tau0_max == peak * modes.tau0);
  eq.add(modes.free == less_equal(fn, 0.0));
  eq.add(mu == sliding_mu(table, modes, w, start_backward_sign));
  return mu * cgeo * fn;
}

}  // namespace causeway::components::mechanics
