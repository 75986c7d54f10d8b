#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Sources.SignalMagneticFlux:
// signal-controlled magnetic flux source (MSL 4.0), e.g. to trace a material's
// magnetisation characteristic through a non-linear flux tube.
//   connectors  port_p, port_n (MagneticPort); Phi (Blocks.Interfaces.RealInput) [Wb]
//   variables   V_m [A]   magnetic potential difference between both ports
//   equations   V_m = port_p.V_m - port_n.V_m;  Phi = port_p.Phi;  0 = port_p.Phi + port_n.Phi
#include "domains/blocks/RealSignal.hpp"
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class SignalMagneticFlux : public domains::magnetic::TwoPortElementary {
 public:
  SignalMagneticFlux();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr Phi, V_m;
};

}  // namespace causeway::components::magnetic
