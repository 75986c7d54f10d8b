#include "components/Blocks/Continuous/PID.hpp"

#include <limits>

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

PID::PID() {
  k = parameter("k", "", 1.0, "Gain");
  Ti = parameter("Ti", "s", 0.5, "Time Constant of Integrator");
  Td = parameter("Td", "s", 0.1, "Time Constant of Derivative block");
  Nd = parameter("Nd", "", 10.0, "The higher Nd, the more ideal the derivative block");
  xi_start = parameter("xi_start", "", 0.0,
                       "Initial or guess value for integrator output (= integrator state)");
  xd_start = parameter("xd_start", "", 0.0, "Initial or guess value for state of derivative block");
  model::Variable& integrator =
      add_variable("xi", "", {.fixed = true, .description = "Integrator state (MSL: I.y)"});
  integrator.start = xi_start;
  xi = integrator.expr();
  model::Variable& derivative = add_variable(
      "xd", "", {.fixed = true, .description = "State of the derivative block (MSL: D.x)"});
  derivative.start = xd_start;
  xd = derivative.expr();
}

void PID::equations(model::Equations& eq) const {
  using symbolic::Expr;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Expr Tf = max(Td / Nd, 100.0 * eps);
  Expr zeroGain = less(abs(Td), eps);
  eq.add(der(xi) == u / Ti);
  eq.add(der(xd) == if_then_else(zeroGain, 0.0, (u - xd) / Tf));
  eq.add(y == k * (u + xi + if_then_else(zeroGain, 0.0, Td / Tf * (u - xd))));
}

CAUSEWAY_COMPONENT(
    PID, "Blocks.Continuous.PID",
    "PID controller in additive description form: k*(1 + 1/(Ti*s) + Td*s/(1 + Td*s/Nd))");

}  // namespace causeway::components::blocks
