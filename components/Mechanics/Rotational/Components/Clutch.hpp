#pragma once
// Mechanics.Rotational.Components.Clutch: clutch based on Coulomb friction
// (MSL 4.0), with stick/slip by state events (friction_modes.hpp: MSL's
// Rotational.Interfaces.PartialFriction) between its two flanges.
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               f_normalized (RealInput) normalized normal force 0..1;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  mu_pos[:, 2] = [0, 0.5]  [w_rel, mu] friction coefficient for w_rel >= 0
//               smoothness = LinearSegments   interpolation in mu_pos
//               peak = 1          mu0_max = peak*mu_pos(0) (peak >= 1)
//               cgeo = 1          geometry constant (N*(r_o + r_i)/2 for N plates)
//               fn_max [N] = 1    maximum normal force
//               w_small [rad/s] = 1e10  (PartialFriction)
//               stateSelect = prefer, phi_nominal [rad] = 1e-4
//               (PartialCompliantWithRelativeStates); useHeatPort = false
//   variables   phi_rel [rad], w_rel [rad/s], a_rel [rad/s2], tau [N.m] (base);
//               mu, fn [N], mu0, lossPower [W]; PartialFriction's w_relfric, a_relfric,
//               tau0, tau0_max, free, sa, startForward, startBackward, locked, mode
//   equations   PartialCompliantWithRelativeStates (phi_rel = flange_b.phi - flange_a.phi,
//               w_rel = der(phi_rel), a_rel = der(w_rel), flange_b.tau = tau,
//               flange_a.tau = -tau), and
//               mu0 = mu_pos(0);  w_relfric = w_rel;  a_relfric = a_rel
//               fn = fn_max*f_normalized;  free = fn <= 0
//               tau0 = mu0*cgeo*fn;  tau0_max = peak*tau0
//               mu = if startForward then mu_pos(w_rel) else if startBackward then -mu_pos(w_rel)
//                    else if pre(mode) == Forward then mu_pos(w_rel) else -mu_pos(-w_rel)
//               tau = if locked then sa else if free then 0 else mu*cgeo*fn
//               lossPower = tau*w_relfric;  heatPort.Q_flow = -lossPower (useHeatPort)
//               and PartialFriction's (friction_modes.hpp)
// Disengaged (f_normalized <= 0) the flanges turn freely (mode Free = 2);
// engaged they slide against cgeo*fn*mu_pos(|w_rel|) and lock when w_rel
// reaches 0, until the torque through the clutch exceeds peak*tau0. An
// inertia J at w0 against a closed clutch on a fixed flange (constant mu)
// stops at t = J*w0/(mu*cgeo*fn_max).
#include "components/Mechanics/Common/normal_force_friction.hpp"
#include "components/Mechanics/Common/state_select.hpp"
#include "components/Mechanics/Rotational/Components/friction_modes.hpp"
#include "components/Thermal/HeatTransfer/Interfaces/conditional_heat_port.hpp"
#include "domains/mechanics/rotational/PartialCompliant.hpp"

namespace causeway::components::rotational {

class Clutch : public domains::rotational::PartialCompliantWithRelativeStates {
 public:
  Clutch();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  mechanics::NormalForceFriction plates_;
  mechanics::FrictionModes modes_;
  thermal::ConditionalHeatPort heat_port_;
  mechanics::RelativeStates relative_states_;
  model::Expr lossPower;
};

}  // namespace causeway::components::rotational
