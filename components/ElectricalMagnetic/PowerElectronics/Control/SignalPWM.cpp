#include "components/ElectricalMagnetic/PowerElectronics/Control/SignalPWM.hpp"

#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::power_electronics {

SignalPWM::SignalPWM()
    : dutyCycle(connector<domains::blocks::RealInput>("dutyCycle")),
      fire(connector<domains::blocks::BooleanOutput>("fire")),
      notFire(connector<domains::blocks::BooleanOutput>("notFire")) {
  f = parameter("f", "Hz", 1000.0, "Switching frequency");
  startTime = parameter("startTime", "s", 0.0, "Start time");
  T_start = discrete_variable("T_start", "s", {.start = 0.0, .description = "Start of the current carrier period"});
  sawtooth = variable("sawtooth", "1", {.description = "Carrier signal, rising from 0 to 1 in each period"});
}

void SignalPWM::equations(model::Equations& eq) const {
  using symbolic::Expr;
  const Expr t = Expr::time();
  eq.add_when(model::WhenClause{
      Expr::create(symbolic::Op::Sample, {startTime, 1.0 / f}), {T_start == t}, {}, {}, {}, {}, {}});
  eq.add(sawtooth == if_then_else(less(t, startTime), 0.0, (t - T_start) * f));
  const Expr duty = min(max(dutyCycle.value, 0.0), 1.0);
  eq.add(fire.value == greater_equal(duty, sawtooth));
  eq.add(notFire.value == electrical::logical_not(fire.value));
}

CAUSEWAY_COMPONENT(SignalPWM, "ElectricalMagnetic.PowerElectronics.Control.SignalPWM",
                   "Pulse width modulation: fire while dutyCycle >= a sawtooth carrier of frequency f");

}  // namespace causeway::components::power_electronics
