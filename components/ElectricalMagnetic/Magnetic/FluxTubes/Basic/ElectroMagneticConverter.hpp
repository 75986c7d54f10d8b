#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Basic.ElectroMagneticConverter: ideal
// coil of N turns coupling an electrical and a magnetic branch (MSL 4.0).
//   connectors  p, n (Pin); port_p, port_n (MagneticPort)
//   parameters  N [1] = 1   number of turns (negative for a left-handed coil)
//   variables   v [V]   voltage p.v - n.v
//               i [A]   current from p through the coil to n (start 0, stateSelect prefer)
//               V_m [A] magnetic potential difference port_p.V_m - port_n.V_m
//               Phi [Wb] flux port_p.Phi into the magnetic circuit
//               Psi [Wb] flux linkage N*Phi (information)
//               L_stat [H] static inductance |Psi/i| (information)
//   equations   v = p.v - n.v;  0 = p.i + n.i;  i = p.i
//               V_m = port_p.V_m - port_n.V_m;  0 = port_p.Phi + port_n.Phi;  Phi = port_p.Phi
//               V_m = i*N          (Ampere's law)
//               N*der(Phi) = -v    (Faraday's law; the sign is Lenz's law)
//               Psi = N*Phi
//               L_stat = noEvent(if |i| > eps then |Psi/i| else |Psi/eps|), eps = 100*DBL_EPSILON
// With port_p connected to port_p of a reluctance R_m and port_n to its
// port_n, the flux through the reluctance is -Phi = N*i/R_m and
// v = N^2/R_m * der(i): an inductance L = N^2/R_m.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"
#include "domains/magnetic/MagneticPort.hpp"

namespace causeway::components::magnetic {

class ElectroMagneticConverter : public model::Component {
 public:
  ElectroMagneticConverter();
  void equations(model::Equations& eq) const override;

 private:
  domains::magnetic::PositiveMagneticPort& port_p;
  domains::magnetic::NegativeMagneticPort& port_n;
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  model::Expr N, v, i, V_m, Phi, Psi, L_stat;
};

}  // namespace causeway::components::magnetic
