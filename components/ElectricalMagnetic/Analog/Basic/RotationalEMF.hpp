#pragma once
// ElectricalMagnetic.Analog.Basic.RotationalEMF: electromotoric force,
// electric/mechanic transformer (MSL 4.0, useSupport = false: the housing is fixed).
//   connectors  p, n (Pin); flange (Mechanics.Rotational.Interfaces.Flange_b)
//   parameters  k [N.m/A] = 1   transformation coefficient
//   variables   v [V], i [A] (OnePort); phi [rad] = flange.phi; w [rad/s] = der(phi)
//   equations   OnePort, and
//               phi = flange.phi;  w = der(phi);  k*w = v;  flange.tau = -k*i
// Power balance: v*i = k*w*i = -w*flange.tau, electrical power in is mechanical
// power out at the flange.
#include "domains/electrical/OnePort.hpp"
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::components::electrical {

class RotationalEMF : public domains::electrical::OnePort {
 public:
  RotationalEMF();
  void equations(model::Equations& eq) const override;

 private:
  domains::rotational::Flange_b& flange;
  model::Expr k, phi, w;
};

}  // namespace causeway::components::electrical
