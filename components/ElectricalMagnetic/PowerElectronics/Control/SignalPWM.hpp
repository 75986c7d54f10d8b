#pragma once
// ElectricalMagnetic.PowerElectronics.Control.SignalPWM: pulse width
// modulation by carrier comparison (MSL 4.0 PowerConverters.DCDC.Control.SignalPWM
// with useConstantDutyCycle = false: a constant duty cycle is a
// Blocks.Sources.Constant connected to dutyCycle).
//   connectors  dutyCycle (RealInput); fire, notFire (BooleanOutput)
//   parameters  f         [Hz] = 1000   switching frequency
//               startTime [s]  = 0      start time of the carrier
//   variables   T_start [s] (discrete: start of the current carrier period); sawtooth
//   equations   when sample(startTime, 1/f) then T_start = time
//               sawtooth = if time < startTime then 0 else (time - T_start)*f   (0 .. 1)
//               fire = min(max(dutyCycle, 0), 1) >= sawtooth;  notFire = not fire
// The carrier restarts at the sample() instants (time events); fire falls at
// the state event dutyCycle = sawtooth, located by root finding.
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::power_electronics {

class SignalPWM : public model::Component {
 public:
  SignalPWM();
  void equations(model::Equations& eq) const override;

 private:
  domains::blocks::RealInput& dutyCycle;
  domains::blocks::BooleanOutput& fire;
  domains::blocks::BooleanOutput& notFire;
  model::Expr f, startTime, T_start, sawtooth;
};

}  // namespace causeway::components::power_electronics
