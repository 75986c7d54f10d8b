#pragma once
// Blocks.Continuous.TransferFunction: linear transfer function (MSL 4.0),
//   y(s) = (b[1]*s^(nb-1) + ... + b[nb]) / (a[1]*s^(na-1) + ... + a[na]) * u(s),
// in controller canonical form with states scaled by a_end, as MSL writes it.
//   connectors  u (RealInput), y (RealOutput)
//   parameters  b[:]       = {1}      numerator coefficients (2*s + 3 is {2, 3})
//               a[:]       = {1}      denominator coefficients (5*s + 6 is {5, 6})
//               initType   = NoInit   NoInit, SteadyState, InitialState, InitialOutput
//               x_start[:] = zeros    initial or guess values of the states (nx of them, or none)
//               y_start    = 0        initial value of the output
//   variables   x[1..nx] (start x_start)  states of the controller canonical form
//               x_scaled[1..nx]           scaled states, x*a_end
//   with        na = size(a), nb = size(b) <= na (proper), nx = na - 1,
//               bb = {0 (na - nb times), b},  d = bb[1]/a[1],
//               a_end = a[na] if a[na] > 100*eps*sqrt(a*a), else 1
//   equations   nx = 0:  y = d*u;  otherwise
//               der(x_scaled[1]) = (-a[2:na]*x_scaled + a_end*u)/a[1]
//               der(x_scaled[i]) = x_scaled[i-1],  i = 2..nx
//               y = ((bb[2:na] - d*a[2:na])*x_scaled)/a_end + d*u
//               x = x_scaled/a_end
//   initial     SteadyState: der(x_scaled) = 0;  InitialState: x_scaled = x_start*a_end;
//               InitialOutput: y = y_start, der(x_scaled[2:nx]) = 0
// The sizes come from a and b as the netlist gives them (configure()): the
// states x[i] and x_scaled[i] are declared there. InitialOutput needs a state.
#include <vector>

#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class TransferFunction : public InitializedBlock<domains::blocks::SISO> {
 public:
  TransferFunction();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  const model::ArrayParameter* b = nullptr;
  const model::ArrayParameter* a = nullptr;
  const model::ArrayParameter* x_start = nullptr;
  model::Expr y_start;
  model::Expr a_end_ = 1.0;                // chosen in configure()
  std::vector<model::Expr> x_, x_scaled_;  // nx of each
};

}  // namespace causeway::components::blocks
