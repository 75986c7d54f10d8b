#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Sources.ConstantMagneticFlux: source of
// constant magnetic flux (MSL 4.0), e.g. a permanent magnet in Norton's
// equivalent circuit. The flux enters at port_p and leaves at port_n.
//   connectors  port_p, port_n (MagneticPort)
//   parameters  Phi [Wb] = 1   magnetic flux
//   variables   V_m [A]        magnetic potential difference between both ports
//   equations   V_m = port_p.V_m - port_n.V_m;  Phi = port_p.Phi;  0 = port_p.Phi + port_n.Phi
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class ConstantMagneticFlux : public domains::magnetic::TwoPortElementary {
 public:
  ConstantMagneticFlux() {
    Phi = parameter("Phi", "Wb", 1.0, "Magnetic flux");
    V_m = variable("V_m", "A", {.description = "Magnetic potential difference between both ports"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(V_m == port_p.V_m - port_n.V_m);
    eq.add(Phi == port_p.Phi);
    eq.add(0.0 == port_p.Phi + port_n.Phi);
  }

 private:
  model::Expr Phi, V_m;
};

}  // namespace causeway::components::magnetic
