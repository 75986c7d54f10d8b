#include "components/Blocks/Math/Harmonic.hpp"

#include <numbers>

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

namespace {

template <class Signal>
model::Expr described(Signal& signal, const std::string& unit, const std::string& description) {
  model::Variable* value = signal.find_variable("");
  value->unit = unit;
  value->description = description;
  return signal.value;
}

}  // namespace

Harmonic::Harmonic() {
  u = connector<domains::blocks::RealInput>("u").value;
  y_rms = described(connector<domains::blocks::RealOutput>("y_rms"), "",
                    "Root mean square of polar representation");
  y_arg = described(connector<domains::blocks::RealOutput>("y_arg"), "rad",
                    "Angle of polar representation");
  f = parameter("f", "Hz", 50.0, "Base frequency");
  k = integer_parameter("k", 1, "Order of harmonic");
  useConjugateComplex =
      boolean_parameter("useConjugateComplex", false, "Gives conjugate complex result if true");
  x0Cos = parameter("x0Cos", "", 0.0, "Start value of cos integrator state");
  x0Sin = parameter("x0Sin", "", 0.0, "Start value of sin integrator state");
  t0 = start_time_parameter(*this);
  mean_cos =
      declare_period_mean(*this, "xCos", "Integrator state of sqrt(2)*cos(2*pi*k*f*time)*u", "yCos",
                          "Last sampled mean of sqrt(2)*cos(2*pi*k*f*time)*u (real part)", x0Cos);
  mean_sin = declare_period_mean(
      *this, "xSin", "Integrator state of sqrt(2)*sin(2*pi*k*f*time)*u", "ySin",
      "Last sampled mean of sqrt(2)*sin(2*pi*k*f*time)*u (imaginary part)", x0Sin);
}

void Harmonic::equations(model::Equations& eq) const {
  using symbolic::Expr;
  const Expr angle = 2.0 * std::numbers::pi * k * f * Expr::time();
  const Expr never(0.0);  // MSL's mean1, mean2 keep yGreaterOrEqualZero = false
  period_mean_equations(eq, mean_cos, std::numbers::sqrt2 * cos(angle) * u, f, t0, never);
  period_mean_equations(eq, mean_sin, std::numbers::sqrt2 * sin(angle) * u, f, t0, never);
  eq.add(y_rms == sqrt(mean_cos.y_last * mean_cos.y_last + mean_sin.y_last * mean_sin.y_last));
  eq.add(y_arg ==
         if_then_else(useConjugateComplex, -1.0, 1.0) * atan2(mean_sin.y_last, mean_cos.y_last));
}

CAUSEWAY_COMPONENT(Harmonic, "Blocks.Math.Harmonic",
                   "Calculate harmonic over period 1/f: rms and angle of the k-th harmonic of u, "
                   "u_k = sqrt(2)*y_rms*cos(k*2*pi*f*time - y_arg), updated each period");

}  // namespace causeway::components::blocks
