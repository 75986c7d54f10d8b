#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Sensors.MagneticPotentialDifferenceSensor:
// ideal magnetic "voltmeter" in parallel, no flux through it (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort); V_m (Blocks.Interfaces.RealOutput) [A]
//   variables   Phi [Wb]   magnetic flux from port_p to port_n (zero)
//   equations   V_m = port_p.V_m - port_n.V_m;  Phi = port_p.Phi;  Phi = 0;
//               0 = port_p.Phi + port_n.Phi
#include "domains/blocks/RealSignal.hpp"
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class MagneticPotentialDifferenceSensor : public domains::magnetic::TwoPortElementary {
 public:
  MagneticPotentialDifferenceSensor();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr V_m, Phi;
};

}  // namespace causeway::components::magnetic
