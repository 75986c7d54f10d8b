#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Sources.ConstantMagneticPotentialDifference:
// constant magnetomotive force (MSL 4.0), e.g. a coil with stationary current
// or a permanent magnet in Thevenin's equivalent circuit.
//   connectors  port_p, port_n (MagneticPort)
//   parameters  V_m [A] = 1   magnetic potential difference (MSL gives no default)
//   variables   Phi [Wb]      magnetic flux from port_p to port_n
//   equations   V_m = port_p.V_m - port_n.V_m;  Phi = port_p.Phi;  0 = port_p.Phi + port_n.Phi
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class ConstantMagneticPotentialDifference : public domains::magnetic::TwoPortElementary {
 public:
  ConstantMagneticPotentialDifference() {
    V_m = parameter("V_m", "A", 1.0, "Magnetic potential difference");
    Phi = variable("Phi", "Wb", {.description = "Magnetic flux from port_p to port_n"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(V_m == port_p.V_m - port_n.V_m);
    eq.add(Phi == port_p.Phi);
    eq.add(0.0 == port_p.Phi + port_n.Phi);
  }

 private:
  model::Expr V_m, Phi;
};

}  // namespace causeway::components::magnetic
