#pragma once
// Blocks.Continuous.Integrator: output the integral of the input signal (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput; start y_start, fixed)
//   parameters  k       = 1   integrator gain
//               y_start = 0   initial value of the output (= state)
//   equations   der(y) = k*u
//   initial     y = y_start   (MSL's default initType = InitialState)
// MSL's initType, use_reset and use_set are not offered: the start is
// always fixed at y_start.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Integrator : public domains::blocks::SISO {
 public:
  Integrator();
  void equations(model::Equations& eq) const override { eq.add(der(y) == k * u); }

 private:
  model::Expr k, y_start;
};

}  // namespace causeway::components::blocks
