#include "components/ElectricalMagnetic/PowerElectronics/Control/InterleavedPWM.hpp"

#include <string>

#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"
#include "core/common/error.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::power_electronics {

InterleavedPWM::InterleavedPWM() {
  n = integer_parameter("n", 3, "Number of legs (interleaved carriers)");
  useConstantDutyCycle =
      boolean_parameter("useConstantDutyCycle", true, "Enables constant duty cycle");
  constantDutyCycle = parameter("constantDutyCycle", "", 0.0, "Constant duty cycle");
  f = parameter("f", "Hz", 1000.0, "Switching frequency");
  startTime = parameter("startTime", "s", 0.0, "Start time");
  duty_ = constantDutyCycle;
}

void InterleavedPWM::configure(const model::ParameterEvaluator& value) {
  const double legs = value(n);
  if (!(legs >= 1) || legs != static_cast<double>(static_cast<long>(legs)))
    throw ModelError("n = " + std::to_string(legs) + " must be an integer >= 1", where(), path());
  if (!(value(f) > 0)) throw ModelError("f must be positive", where(), path());
  if (value(useConstantDutyCycle) == 0.0)
    duty_ = connector<domains::blocks::RealInput>("dutyCycle").value;
  const auto count = static_cast<long>(legs);
  for (long k = 1; k <= count; ++k)
    fire_.push_back(
        connector<domains::blocks::BooleanOutput>("fire[" + std::to_string(k) + "]").value);
  for (long k = 1; k <= count; ++k)
    notFire_.push_back(
        connector<domains::blocks::BooleanOutput>("notFire[" + std::to_string(k) + "]").value);
  for (long k = 1; k <= count; ++k) {
    const std::string index = "[" + std::to_string(k) + "]";
    const model::Expr shift = startTime + static_cast<double>(k - 1) / (n * f);
    T_start_.push_back(discrete_variable(
        "T_start" + index, "s", {.description = "Start of the current carrier period of the leg"}));
    find_variable("T_start" + index)->start =
        shift - 1.0 / f;  // the period before the leg's first sample()
    sawtooth_.push_back(
        variable("sawtooth" + index, "1",
                 {.description = "Carrier of the leg, rising from 0 to 1 in each period"}));
  }
}

void InterleavedPWM::equations(model::Equations& eq) const {
  using symbolic::Expr;
  const Expr t = Expr::time();
  const Expr duty = min(max(duty_, 0.0), 1.0);
  for (std::size_t k = 0; k < fire_.size(); ++k) {
    const Expr shift = startTime + static_cast<double>(k) / (n * f);
    eq.add_when(model::WhenClause{Expr::create(symbolic::Op::Sample, {shift, 1.0 / f}),
                                  {T_start_[k] == t},
                                  {},
                                  {},
                                  {},
                                  {},
                                  {}});
    eq.add(sawtooth_[k] == if_then_else(less(t, startTime), 0.0, (t - T_start_[k]) * f));
    eq.add(fire_[k] == greater_equal(duty, sawtooth_[k]));
    eq.add(notFire_[k] == electrical::logical_not(fire_[k]));
  }
}

CAUSEWAY_COMPONENT(InterleavedPWM, "ElectricalMagnetic.PowerElectronics.Control.InterleavedPWM",
                   "Interleaved PWM of n legs: fire[k] while the duty cycle >= a sawtooth carrier "
                   "shifted by (k - 1)/n period");

}  // namespace causeway::components::power_electronics
