#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.TwoPortElementary / TwoPort
// (MSL 4.0): the partial bases of flux tube elements.
//
// TwoPortElementary: the two ports only.
//   connectors  port_p (PositiveMagneticPort), port_n (NegativeMagneticPort)
//
// TwoPort: two ports, one flux through.
//   variables   V_m [A]  magnetic potential difference port_p.V_m - port_n.V_m
//               Phi [Wb] magnetic flux from port_p to port_n
//   equations   V_m = port_p.V_m - port_n.V_m;  Phi = port_p.Phi;
//               0 = port_p.Phi + port_n.Phi
#include "core/model/component.hpp"
#include "domains/magnetic/MagneticPort.hpp"

namespace causeway::domains::magnetic {

class TwoPortElementary : public model::Component {
 public:
  TwoPortElementary()
      : port_p(connector<PositiveMagneticPort>("port_p")),
        port_n(connector<NegativeMagneticPort>("port_n")) {}

 protected:
  PositiveMagneticPort& port_p;
  NegativeMagneticPort& port_n;
};

class TwoPort : public TwoPortElementary {
 public:
  TwoPort() {
    V_m = variable("V_m", "A", {.description = "Magnetic potential difference between both ports"});
    Phi = variable("Phi", "Wb", {.description = "Magnetic flux from port_p to port_n"});
  }
  void equations(model::Equations& eq) const override {
    eq.add(V_m == port_p.V_m - port_n.V_m);
    eq.add(Phi == port_p.Phi);
    eq.add(0.0 == port_p.Phi + port_n.Phi);
  }

 protected:
  model::Expr V_m, Phi;
};

}  // namespace causeway::domains::magnetic
