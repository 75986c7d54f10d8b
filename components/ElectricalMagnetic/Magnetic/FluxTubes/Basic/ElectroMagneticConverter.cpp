#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Basic/ElectroMagneticConverter.hpp"

#include <limits>

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

ElectroMagneticConverter::ElectroMagneticConverter()
    : port_p(connector<domains::magnetic::PositiveMagneticPort>("port_p")),
      port_n(connector<domains::magnetic::NegativeMagneticPort>("port_n")),
      p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")) {
  v = variable("v", "V", {.description = "Voltage"});
  i = variable(
      "i", "A",
      {.start = 0.0, .state_select = model::StateSelect::Prefer, .description = "Current"});
  V_m = variable("V_m", "A", {.description = "Magnetic potential difference"});
  Phi = variable("Phi", "Wb", {.description = "Magnetic flux coupled into magnetic circuit"});
  N = parameter("N", "", 1.0, "Number of turns");
  Psi = variable("Psi", "Wb", {.description = "Flux linkage"});
  L_stat = variable("L_stat", "H", {.description = "Static inductance abs(Psi/i)"});
}

void ElectroMagneticConverter::equations(model::Equations& eq) const {
  eq.add(v == p.v - n.v);
  eq.add(0.0 == p.i + n.i);
  eq.add(i == p.i);

  eq.add(V_m == port_p.V_m - port_n.V_m);
  eq.add(0.0 == port_p.Phi + port_n.Phi);
  eq.add(Phi == port_p.Phi);

  eq.add(V_m == i * N);        // Ampere's law
  eq.add(N * der(Phi) == -v);  // Faraday's law

  // For information only; MSL's eps = 100*Modelica.Constants.eps.
  const double eps = 100.0 * std::numeric_limits<double>::epsilon();
  eq.add(Psi == N * Phi);
  eq.add(L_stat == no_event(if_then_else(greater(abs(i), eps), abs(Psi / i), abs(Psi / eps))));
}

CAUSEWAY_COMPONENT(ElectroMagneticConverter,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Basic.ElectroMagneticConverter",
                   "Ideal electromagnetic energy conversion by a coil of N turns: V_m = i*N, "
                   "N*der(Phi) = -v");

}  // namespace causeway::components::magnetic
