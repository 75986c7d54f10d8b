#pragma once
// Blocks.Continuous.PID: PID controller in additive description form
// (MSL 4.0), k*(1 + 1/(Ti*s) + Td*s/(1 + Td*s/Nd)). MSL builds it from the
// blocks P (Gain), I (Integrator), D (Derivative), Gain and Add; here the
// same equations are written directly, with the integrator state xi (MSL's
// I.y) and the derivative state xd (MSL's D.x).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k              = 1              gain
//               Ti       [s]   = 0.5            time constant of the integrator
//               Td       [s]   = 0.1            time constant of the derivative block
//               Nd             = 10             the higher Nd, the more ideal the derivative block
//               initType       = InitialState   NoInit, SteadyState, InitialState, InitialOutput
//               xi_start       = 0              initial or guess value of the integrator state
//               xd_start       = 0              initial or guess value of the D block's state
//               y_start        = 0              initial value of the output
//   variables   xi (start xi_start), xd (start xd_start)
//   equations   Tf = max(Td/Nd, 100*eps)              (MSL: D.T)
//               der(xi) = u/Ti
//               der(xd) = if zeroGain then 0 else (u - xd)/Tf
//               y = k*(u + xi + (if zeroGain then 0 else Td/Tf*(u - xd)))
//               with zeroGain = abs(Td) < eps      (MSL Derivative's zeroGain)
//   initial     as MSL's table: I gets SteadyState (der(xi) = 0) or InitialState
//               (xi = xi_start), else NoInit; D gets SteadyState (der(xd) = 0,
//               xd = u when zeroGain) for SteadyState and InitialOutput, InitialState
//               (xd = xd_start), else NoInit; InitialOutput adds y = y_start.
#include "components/Blocks/Continuous/initialization.hpp"
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class PID : public InitializedBlock<domains::blocks::SISO> {
 public:
  PID();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, Ti, Td, Nd, xi_start, xd_start, y_start, xi, xd;
  bool zero_gain_ = false;  // of the configured Td
};

}  // namespace causeway::components::blocks
