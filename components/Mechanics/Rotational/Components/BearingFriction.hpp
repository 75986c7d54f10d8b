#pragma once
// Mechanics.Rotational.Components.BearingFriction: Coulomb friction in
// bearings (MSL 4.0, useSupport = false, useHeatPort = false), with stick/slip
// by state events (friction_modes.hpp: MSL's Rotational.Interfaces.PartialFriction).
//   connectors  flange_a, flange_b (Flange_a, Flange_b)
//   parameters  tau_Coulomb [N.m]       = 1     sliding friction torque at w = 0
//               tau_prop    [N.m.s/rad] = 0     velocity dependent (viscous) friction
//               peak                    = 1     static friction = peak*tau_Coulomb (>= 1)
//               w_small     [rad/s]     = 1e10  (PartialFriction)
//   variables   phi [rad], w [rad/s], a [rad/s2], tau [N.m] friction torque,
//               lossPower [W]; PartialFriction's w_relfric, a_relfric, tau0, tau0_max,
//               free, sa, startForward, startBackward, locked, mode
//   equations   phi = flange_a.phi;  flange_b.phi = flange_a.phi;  w = der(phi);  a = der(w)
//               w_relfric = w;  a_relfric = a;  flange_a.tau + flange_b.tau - tau = 0
//               tau0 = tau_Coulomb;  tau0_max = peak*tau0;  free = false
//               tau = if locked then sa
//                     else if startForward or (not startBackward and pre(mode) == Forward)
//                       then tau_pos(w) else -tau_pos(-w)
//               tau_pos(w) = tau_Coulomb + tau_prop*w;  lossPower = tau*w_relfric
//               and PartialFriction's (friction_modes.hpp)
// Differs from MSL: MSL gives the sliding characteristic as a table
// tau_pos[:, 2] = [w, tau] (default [0, 1]) interpolated linearly; here it is
// the straight line tau_pos(w) = tau_Coulomb + tau_prop*w (the defaults are
// MSL's default table). With several points MSL extrapolates through the last
// two, so a two-point table [0, tau_Coulomb; 1, tau_Coulomb + tau_prop] is
// this law. While sliding the bearing brakes with tau_pos(|w|) against the
// motion; it sticks when w reaches 0 and breaks loose when the torque on it
// exceeds peak*tau_Coulomb.
#include "components/Mechanics/Rotational/Components/friction_modes.hpp"
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class BearingFriction : public domains::rotational::PartialElementaryTwoFlangesAndSupport2 {
 public:
  BearingFriction();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr tau_Coulomb, tau_prop, peak;
  mechanics::FrictionModes friction_;
  model::Expr phi, tau, w, a, lossPower;
};

}  // namespace causeway::components::rotational
