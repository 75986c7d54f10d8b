#pragma once
// Blocks.Continuous.PID: PID controller in additive description form
// (MSL 4.0), k*(1 + 1/(Ti*s) + Td*s/(1 + Td*s/Nd)). MSL builds it from the
// blocks P (Gain), I (Integrator), D (Derivative), Gain and Add; here the
// same equations are written directly, with the integrator state xi (MSL's
// I.y) and the derivative state xd (MSL's D.x).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  k            = 1     gain
//               Ti     [s]   = 0.5   time constant of the integrator
//               Td     [s]   = 0.1   time constant of the derivative block
//               Nd           = 10    the higher Nd, the more ideal the derivative block
//               xi_start     = 0     initial value of the integrator output (= state)
//               xd_start     = 0     initial value of the derivative block's state
//   variables   xi (start xi_start, fixed), xd (start xd_start, fixed)
//   equations   Tf = max(Td/Nd, 100*eps)              (MSL: D.T)
//               der(xi) = u/Ti
//               der(xd) = if zeroGain then 0 else (u - xd)/Tf
//               y = k*(u + xi + (if zeroGain then 0 else Td/Tf*(u - xd)))
//               with zeroGain = abs(Td) < eps      (MSL Derivative's zeroGain)
// Both states start fixed, as MSL's default initType = InitialState; the
// netlist can free them ({fixed: false}) for other initial equations.
// initType and y_start are not offered.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class PID : public domains::blocks::SISO {
 public:
  PID();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr k, Ti, Td, Nd, xi_start, xd_start, xi, xd;
};

}  // namespace causeway::components::blocks
