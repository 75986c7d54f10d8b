#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Basic.ConstantPermeance: constant
// permeance, not computed from a geometry (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  G_m [H] = 1   magnetic permeance
//   variables   V_m [A], Phi [Wb] (TwoPort)
//   equations   TwoPort, and  G_m*V_m = Phi
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class ConstantPermeance : public domains::magnetic::TwoPort {
 public:
  ConstantPermeance() { G_m = parameter("G_m", "H", 1.0, "Magnetic permeance"); }
  void equations(model::Equations& eq) const override {
    TwoPort::equations(eq);
    eq.add(G_m * V_m == Phi);
  }

 private:
  model::Expr G_m;
};

}  // namespace causeway::components::magnetic
