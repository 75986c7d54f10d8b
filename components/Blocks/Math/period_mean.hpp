#pragma once
// The mean over each period 1/f of Blocks.Math.Mean (MSL 4.0), shared by Mean,
// RootMeanSquare (the mean of u^2) and Harmonic (two means):
//   der(x) = u                                  initial x = x0, y_last = 0
//   when sample(t0 + 1/f, 1/f) then
//     y_last = if not nonnegative then f*pre(x) else max(0.0, f*pre(x));
//     reinit(x, 0);
//   end when
// MSL's t0 is a parameter fixed at initialization (t0 = time); the engine's
// sample() needs its start before that, so t0 is an ordinary parameter, 0 by
// default: the experiment's start time, to be set when that is not 0.
#include <string>

#include "core/model/component.hpp"

namespace causeway::components::blocks {

struct PeriodMean {
  symbolic::Expr x;       // integrator state
  symbolic::Expr y_last;  // last sampled mean value (discrete)
};

// Declares x (start x0, fixed) and y_last (start 0) on `block` under the given names.
inline PeriodMean declare_period_mean(model::Component& block, const std::string& x_name,
                                      const std::string& x_description,
                                      const std::string& y_last_name,
                                      const std::string& y_last_description,
                                      const symbolic::Expr& x0) {
  model::Variable& x =
      block.add_variable(x_name, "", {.fixed = true, .description = x_description});
  x.start = x0;
  model::Variable& y_last =
      block.add_variable(y_last_name, "", {.description = y_last_description});
  y_last.variability = model::Variability::Discrete;
  y_last.start = symbolic::Expr(0.0);
  return {x.expr(), y_last.expr()};
}

inline void period_mean_equations(model::Equations& eq, const PeriodMean& mean,
                                  const symbolic::Expr& u, const symbolic::Expr& f,
                                  const symbolic::Expr& t0, const symbolic::Expr& nonnegative) {
  using symbolic::Expr;
  eq.add(der(mean.x) == u);
  const Expr period = 1.0 / f;
  const Expr sampled = f * pre(mean.x);
  model::WhenClause reset;
  reset.condition = Expr::create(symbolic::Op::Sample, {t0 + period, period});
  reset.equations.push_back(mean.y_last == if_then_else(nonnegative, max(0.0, sampled), sampled));
  reset.reinits.push_back({mean.x, Expr(0.0)});
  eq.add_when(std::move(reset));
}

// The t0 parameter of the blocks above.
inline symbolic::Expr start_time_parameter(model::Component& block) {
  return block
      .add_parameter("t0", "s", symbolic::Expr(0.0),
                     "Start time of simulation (MSL sets it at initialization; give the "
                     "experiment's startTime when it is not 0)")
      .expr();
}

}  // namespace causeway::components::blocks
