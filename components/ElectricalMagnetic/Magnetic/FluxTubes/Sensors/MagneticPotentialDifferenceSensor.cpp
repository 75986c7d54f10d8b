#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Sensors/MagneticPotentialDifferenceSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

MagneticPotentialDifferenceSensor::MagneticPotentialDifferenceSensor() {
  auto& output = connector<domains::blocks::RealOutput>("V_m");
  model::Variable* value = output.find_variable("");
  value->unit = "A";
  value->description = "Magnetic potential difference between ports p and n as output signal";
  V_m = output.value;
  Phi = variable("Phi", "Wb", {.description = "Magnetic flux from port_p to port_n"});
}

void MagneticPotentialDifferenceSensor::equations(model::Equations& eq) const {
  eq.add(V_m == port_p.V_m - port_n.V_m);
  eq.add(Phi == port_p.Phi);
  eq.add(Phi == 0.0);
  eq.add(0.0 == port_p.Phi + port_n.Phi);
}

CAUSEWAY_COMPONENT(
    MagneticPotentialDifferenceSensor,
    "ElectricalMagnetic.Magnetic.FluxTubes.Sensors.MagneticPotentialDifferenceSensor",
    "Ideal magnetic potential difference sensor: output V_m = port_p.V_m - "
    "port_n.V_m, no flux through it");

}  // namespace causeway::components::magnetic
