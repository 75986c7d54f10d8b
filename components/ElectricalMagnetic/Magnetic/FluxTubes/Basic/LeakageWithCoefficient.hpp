#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Basic.LeakageWithCoefficient: leakage
// reluctance given as a share of the total reluctance of a useful flux path
// (MSL 4.0; not for dynamic simulation of actuators, whose useful reluctance
// changes with the armature position).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  c_usefulFlux [1]   = 0.7  useful flux / total flux
//               R_mUsefulTot [1/H] = 1    total reluctance of the useful flux path
//   variables   V_m [A], Phi [Wb] (TwoPort); R_m [1/H], G_m [H]
//   equations   TwoPort (BaseClasses.Leakage), and
//               V_m = Phi*R_m;  R_m = 1/G_m;
//               (1 - c_usefulFlux)*R_m = c_usefulFlux*R_mUsefulTot
// MSL 4.0 declares R_mUsefulTot as an `input SI.Reluctance` bound by a
// modifier (later versions make it a RealInput connector); here it is a
// parameter, which is what a modifier with a parameter expression gives.
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class LeakageWithCoefficient : public domains::magnetic::TwoPort {
 public:
  LeakageWithCoefficient();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr c_usefulFlux, R_mUsefulTot, R_m, G_m;
};

}  // namespace causeway::components::magnetic
