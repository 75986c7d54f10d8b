#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Sources/SignalMagneticFlux.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

SignalMagneticFlux::SignalMagneticFlux() {
  auto& input = connector<domains::blocks::RealInput>("Phi");
  model::Variable* value = input.find_variable("");
  value->unit = "Wb";
  value->description = "Magnetic flux";
  Phi = input.value;
  V_m = variable("V_m", "A", {.description = "Magnetic potential difference between both ports"});
}

void SignalMagneticFlux::equations(model::Equations& eq) const {
  eq.add(V_m == port_p.V_m - port_n.V_m);
  eq.add(Phi == port_p.Phi);
  eq.add(0.0 == port_p.Phi + port_n.Phi);
}

CAUSEWAY_COMPONENT(SignalMagneticFlux,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Sources.SignalMagneticFlux",
                   "Signal-controlled magnetic flux source: port_p.Phi = input Phi");

}  // namespace causeway::components::magnetic
