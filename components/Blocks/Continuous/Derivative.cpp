#include "components/Blocks/Continuous/Derivative.hpp"

#include <limits>

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Derivative::Derivative() {
  k = parameter("k", "", 1.0, "Gains");
  T = parameter("T", "s", 0.01, "Time constants (T>0 required; T=0 is ideal derivative block)");
  x_start = parameter("x_start", "", 0.0, "Initial or guess value of state");
  model::Variable& state = add_variable("x", "", {.description = "State of block"});
  state.start = x_start;
  x = state.expr();
}

void Derivative::equations(model::Equations& eq) const {
  using symbolic::Expr;
  Expr zeroGain = less(abs(k), std::numeric_limits<double>::epsilon());
  eq.add(der(x) == if_then_else(zeroGain, 0.0, (u - x) / T));
  eq.add(y == if_then_else(zeroGain, 0.0, k * (u - x) / T));
}

CAUSEWAY_COMPONENT(Derivative, "Blocks.Continuous.Derivative",
                   "Approximated derivative block: y = k/T*(u - x), der(x) = (u - x)/T");

}  // namespace causeway::components::blocks
