#include "components/ElectricalMagnetic/Magnetic/FluxTubes/Sensors/MagneticFluxSensor.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::magnetic {

MagneticFluxSensor::MagneticFluxSensor() {
  auto& output = connector<domains::blocks::RealOutput>("Phi");
  model::Variable* value = output.find_variable("");
  value->unit = "Wb";
  value->description = "Magnetic flux from port p to port n as output signal";
  Phi = output.value;
}

void MagneticFluxSensor::equations(model::Equations& eq) const {
  eq.add(port_p.V_m == port_n.V_m);
  eq.add(Phi == port_p.Phi);
  eq.add(0.0 == port_p.Phi + port_n.Phi);
}

CAUSEWAY_COMPONENT(
    MagneticFluxSensor, "ElectricalMagnetic.Magnetic.FluxTubes.Sensors.MagneticFluxSensor",
    "Ideal magnetic flux sensor: output Phi = port_p.Phi, no magnetic potential drop");

}  // namespace causeway::components::magnetic
