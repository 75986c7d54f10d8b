#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Basic.Ground: zero magnetic potential
// (MSL 4.0). Every magnetic network needs at least one.
//   connectors  port (PositiveMagneticPort)
//   equations   port.V_m = 0
#include "core/model/component.hpp"
#include "domains/magnetic/MagneticPort.hpp"

namespace causeway::components::magnetic {

class Ground : public model::Component {
 public:
  Ground() : port(connector<domains::magnetic::PositiveMagneticPort>("port")) {}
  void equations(model::Equations& eq) const override { eq.add(port.V_m == 0.0); }

 private:
  domains::magnetic::PositiveMagneticPort& port;
};

}  // namespace causeway::components::magnetic
