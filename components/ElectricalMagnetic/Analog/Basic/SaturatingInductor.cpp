#include "components/ElectricalMagnetic/Analog/Basic/SaturatingInductor.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::electrical {

SaturatingInductor::SaturatingInductor() {
  Inom = parameter("Inom", "A", 1.0, "Nominal current");
  Lnom = parameter("Lnom", "H", 1.0, "Nominal inductance at Nominal current");
  Lzer = add_parameter("Lzer", "H", 2.0 * Lnom, "Inductance near current=0").expr();
  Linf = add_parameter("Linf", "H", Lnom / 2.0, "Inductance at large currents").expr();
  find_variable("i")->start = 0.0;  // MSL: extends OnePort(i(start=0))
  Lact = variable("Lact", "H", {.description = "Present inductance"});
  find_variable("Lact")->start = Lzer;
  Psi = variable("Psi", "Wb", {.description = "Present flux"});
}

void SaturatingInductor::configure(const model::ParameterEvaluator& value) {
  const double inom = value(Inom), lnom = value(Lnom), lzer = value(Lzer), linf = value(Linf);
  if (!(lzer > lnom * (1 + 1e-15)))
    throw ModelError(
        "Lzer (= " + std::to_string(lzer) + ") has to be > Lnom (= " + std::to_string(lnom) + ")",
        where(), path());
  if (!(linf < lnom * (1 - 1e-15)))
    throw ModelError(
        "Linf (= " + std::to_string(linf) + ") has to be < Lnom (= " + std::to_string(lnom) + ")",
        where(), path());
  if (!(inom > 0))
    throw ModelError("Inom (= " + std::to_string(inom) + ") has to be > 0", where(), path());
  // MSL's initial equation (Lnom - Linf)/(Lzer - Linf) = x*(pi/2 - atan(x)), x = Ipar/Inom.
  const double ratio = (lnom - linf) / (lzer - linf);
  auto g = [](double x) { return x * (std::numbers::pi / 2 - std::atan(x)); };
  double low = 0.0, high = 1.0;
  while (g(high) < ratio) high *= 2;  // g < 1 rises toward 1: a root exists for ratio < 1
  for (int k = 0; k < 200 && high - low > 1e-15 * high; ++k) {
    const double mid = (low + high) / 2;
    (g(mid) < ratio ? low : high) = mid;
  }
  Ipar = add_parameter("Ipar", "A", model::Expr(inom * (low + high) / 2),
                       "Current where the flux bends, from Lnom at Inom")
             .expr();
}

void SaturatingInductor::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  constexpr double small = 1e-60;  // Modelica.Constants.small
  eq.add(Lact == Linf + (Lzer - Linf) * if_then_else(no_event(less(abs(i) / Ipar, small)), 1.0,
                                                     atan(i / Ipar) / (i / Ipar)));
  eq.add(Psi == Linf * i + (Lzer - Linf) * Ipar * atan(i / Ipar));
  eq.add(v == der(Psi));
}

CAUSEWAY_COMPONENT(SaturatingInductor, "ElectricalMagnetic.Analog.Basic.SaturatingInductor",
                   "Inductor with saturation: Psi = Linf*i + (Lzer - Linf)*Ipar*atan(i/Ipar), "
                   "v = der(Psi); Lact = Lnom at Inom");

}  // namespace causeway::components::electrical
