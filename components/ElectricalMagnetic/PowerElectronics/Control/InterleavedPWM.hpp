#pragma once
// ElectricalMagnetic.PowerElectronics.Control.InterleavedPWM: pulse width
// modulation of n legs by carrier comparison, the carriers phase-shifted by
// 1/n period from one leg to the next (interleaving), all with one duty
// cycle. Each leg is SignalPWM's modulator (MSL 4.0
// PowerConverters.DCDC.Control.SignalPWM, whose parameters it keeps).
//   connectors  dutyCycle (RealInput; only when useConstantDutyCycle = false);
//               fire[1..n], notFire[1..n] (BooleanOutput)
//   parameters  n                    = 3      number of legs (Integer, n >= 1)
//               useConstantDutyCycle = true   true: the duty cycle is constantDutyCycle
//               constantDutyCycle    = 0      constant duty cycle
//               f         [Hz]       = 1000   switching frequency
//               startTime [s]        = 0      start time of leg 1's carrier
//   variables   T_start[k] [s] (discrete: start of leg k's current carrier period); sawtooth[k]
//   equations   for leg k = 1..n, with its shift t_k = startTime + (k - 1)/(n*f):
//               when sample(t_k, 1/f) then T_start[k] = time   (T_start[k] starts at t_k - 1/f)
//               sawtooth[k] = if time < startTime then 0 else (time - T_start[k])*f   (0 .. 1)
//               fire[k] = min(max(duty, 0), 1) >= sawtooth[k];  notFire[k] = not fire[k]
//               duty = constantDutyCycle, or dutyCycle
// Leg k's carrier runs from startTime, already at the phase 1 - (k - 1)/n,
// so every leg fires for the fraction duty of each period and the rising
// edges of consecutive legs are 1/(n*f) apart. The carriers restart at the
// sample() instants (time events); fire[k] falls at the state event
// duty = sawtooth[k]. The connectors are declared once n is known (configure()).
#include <vector>

#include "core/model/component.hpp"

namespace causeway::components::power_electronics {

class InterleavedPWM : public model::Component {
 public:
  InterleavedPWM();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr n, useConstantDutyCycle, constantDutyCycle, f, startTime;
  model::Expr duty_;  // the duty cycle's source: constantDutyCycle or the input's value
  std::vector<model::Expr> fire_, notFire_, T_start_, sawtooth_;  // n of each
};

}  // namespace causeway::components::power_electronics
