#pragma once
// Mechanics.Rotational.Components.BearingFriction: Coulomb friction in
// bearings (MSL 4.0), with stick/slip by state events (friction_modes.hpp:
// MSL's Rotational.Interfaces.PartialFriction).
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               support (Support), only if useSupport;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  tau_pos[:, 2] = [0, 1]  [w, tau] sliding friction characteristic (w >= 0)
//               smoothness = LinearSegments   interpolation in tau_pos (Blocks.Types.Smoothness)
//               peak          = 1       static friction = peak*tau_pos(0) (>= 1)
//               w_small     [rad/s]     = 1e10  (PartialFriction)
//               useSupport = false, useHeatPort = false
//   variables   phi [rad], w [rad/s], a [rad/s2], tau [N.m] friction torque,
//               lossPower [W]; PartialFriction's w_relfric, a_relfric, tau0, tau0_max,
//               free, sa, startForward, startBackward, locked, mode
//   equations   phi = flange_a.phi - phi_support;  flange_b.phi = flange_a.phi
//               w = der(phi);  a = der(w);  w_relfric = w;  a_relfric = a
//               flange_a.tau + flange_b.tau - tau = 0
//               tau0 = tau_pos(0);  tau0_max = peak*tau0;  free = false
//               tau = if locked then sa
//                     else if startForward or (not startBackward and pre(mode) == Forward)
//                       then tau_pos(w) else -tau_pos(-w)
//               lossPower = tau*w_relfric
//               and PartialFriction's (friction_modes.hpp);
//               support.tau = -flange_a.tau - flange_b.tau (useSupport, else phi_support = 0);
//               heatPort.Q_flow = -lossPower (useHeatPort)
// tau_pos is extrapolated through its last two rows (sliding_characteristic.hpp). While sliding
// the bearing brakes with tau_pos(|w|) against the motion; it sticks when w
// reaches 0 and breaks loose when the torque on it exceeds peak*tau_pos(0).
#include "components/Mechanics/Common/housing_friction.hpp"
#include "components/Mechanics/Rotational/Components/sliding_characteristic.hpp"
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class BearingFriction : public domains::rotational::PartialElementaryTwoFlangesAndSupport2 {
 public:
  BearingFriction();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  const model::ArrayParameter& tau_pos;
  model::Expr smoothness, peak;
  SlidingCharacteristic characteristic_;
  mechanics::HousingFriction<mechanics::RotationalHousing> shaft_;
  model::Expr phi, tau, w, a, lossPower;
};

}  // namespace causeway::components::rotational
