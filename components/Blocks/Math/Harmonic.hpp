#pragma once
// Blocks.Math.Harmonic: calculate harmonic over period 1/f (MSL 4.0).
//   connectors  u (RealInput), y_rms (RealOutput), y_arg [rad] (RealOutput)
//   parameters  f [Hz] = 50                  base frequency
//               k = 1                        order of harmonic
//               useConjugateComplex = false  gives conjugate complex result if true
//               x0Cos = 0, x0Sin = 0         start values of the cos and sin integrator states
//               t0 [s] = 0                   start time of simulation (see period_mean.hpp)
//   variables   xCos, xSin (integrator states), yCos, ySin (discrete, last sampled means)
//   equations   two Means (MSL's mean1, mean2) over 1/f of
//                 sqrt(2)*cos(2*pi*k*f*time)*u  (xCos -> yCos, the real part)
//                 sqrt(2)*sin(2*pi*k*f*time)*u  (xSin -> ySin, the imaginary part)
//               y_rms = sqrt(yCos^2 + ySin^2)
//               y_arg = (if useConjugateComplex then -1 else 1)*atan2(ySin, yCos)
// MSL's convention: the harmonic is sqrt(2)*y_rms*cos(k*2*pi*f*t - y_arg)
// (cos(... + y_arg) if useConjugateComplex), so u = A*sin(2*pi*k*f*t + phi)
// gives y_rms = A/sqrt(2) and y_arg = pi/2 - phi. The outputs are updated
// after each period 1/f. MSL's Cosine and Sine sources (startTime = 0) are
// written here without their "0 before time 0", the same from time 0 on.
#include "components/Blocks/Math/period_mean.hpp"
#include "core/model/component.hpp"

namespace causeway::components::blocks {

class Harmonic : public model::Component {
 public:
  Harmonic();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr u, y_rms, y_arg;
  model::Expr f, k, useConjugateComplex, x0Cos, x0Sin, t0;
  PeriodMean mean_cos, mean_sin;
};

}  // namespace causeway::components::blocks
