#pragma once
// ElectricalMagnetic.Magnetic.FluxTubes.Basic.ConstantReluctance: constant
// reluctance, not computed from a geometry (MSL 4.0).
//   connectors  port_p, port_n (MagneticPort)
//   parameters  R_m [1/H] = 1   magnetic reluctance
//   variables   V_m [A], Phi [Wb] (TwoPort)
//   equations   TwoPort, and  V_m = Phi*R_m
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::components::magnetic {

class ConstantReluctance : public domains::magnetic::TwoPort {
 public:
  ConstantReluctance() { R_m = parameter("R_m", "1/H", 1.0, "Magnetic reluctance"); }
  void equations(model::Equations& eq) const override {
    TwoPort::equations(eq);
    eq.add(V_m == Phi * R_m);
  }

 private:
  model::Expr R_m;
};

}  // namespace causeway::components::magnetic
