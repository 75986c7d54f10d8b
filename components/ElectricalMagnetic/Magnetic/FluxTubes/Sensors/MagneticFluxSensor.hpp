#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Sensors.MagneticFluxSensor: ideal flux
// meter in series, no magnetic potential drop (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort); Phi (Blocks.Interfaces.RealOutput) [Wb]
//   equations   port_p.V_m = port_n.V_m;  Phi = port_p.Phi;  0 = port_p.Phi + port_n.Phi
#include "domains/blocks/RealSignal.hpp"
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class MagneticFluxSensor : public domains::magnetic::TwoPortElementary {
 public:
  MagneticFluxSensor();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr Phi;
};

}  // namespace causeway::components::magnetic
