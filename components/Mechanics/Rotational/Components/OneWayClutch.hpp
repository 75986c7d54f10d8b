#pragma once
// Mechanics.Rotational.Components.OneWayClutch: parallel connection of a
// freewheel and a clutch (MSL 4.0). One constraint torque instead of two
// (a freewheel and a clutch both stuck would leave it undetermined); only
// w_rel >= 0 is possible: the freewheel locks whenever w_rel would go negative.
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               f_normalized (RealInput) normalized normal force 0..1;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  mu_pos[:, 2] = [0, 0.5], smoothness = LinearSegments, peak = 1, cgeo = 1,
//               fn_max [N] = 1 (as Clutch);  w_small [rad/s] = 1e10
//               stateSelect = prefer, phi_nominal [rad] = 1e-4
//               (PartialCompliantWithRelativeStates); useHeatPort = false
//   variables   phi_rel [rad], w_rel [rad/s], a_rel [rad/s2], tau [N.m] (base);
//               u, mu, fn [N], mu0, lossPower [W]; startForward, locked, stuck (Boolean,
//               start false); tau0, tau0_max [N.m], free (Boolean), sa (MSL: protected)
//   equations   base, and  mu0 = mu_pos(0)
//               u = f_normalized;  free = u <= 0;  fn = if free then 0 else fn_max*u
//               tau0 = mu0*cgeo*fn;  tau0_max = if free then tau0_max_low else peak2*tau0
//                 (tau0_max_low = eps0*mu0*cgeo*fn_max, peak2 = max(peak, 1 + eps0), eps0 = 1e-4)
//               startForward = pre(stuck) and (sa > tau0_max or pre(startForward) and sa > tau0
//                                              or w_rel > w_small) or initial() and w_rel > 0
//               locked = pre(stuck) and not startForward
//               mu = mu_pos(w_rel)
//               a_rel = if locked then 0 else sa - tau0
//               tau = if locked then sa else if free then 0 else mu*cgeo*fn
//               stuck = locked or w_rel <= 0
//               lossPower = if stuck then 0 else tau*w_rel;  heatPort.Q_flow = -lossPower
// Stuck (locked), the clutch carries any torque that drives w_rel negative
// (the freewheel) and up to tau0_max forward; it slides forward (w_rel > 0)
// with mu_pos(w_rel)*cgeo*fn, or with no torque at all while disengaged.
#include "components/Mechanics/Common/normal_force_friction.hpp"
#include "components/Mechanics/Common/state_select.hpp"
#include "components/Thermal/HeatTransfer/Interfaces/conditional_heat_port.hpp"
#include "domains/mechanics/rotational/PartialCompliant.hpp"

namespace causeway::components::rotational {

class OneWayClutch : public domains::rotational::PartialCompliantWithRelativeStates {
 public:
  OneWayClutch();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  mechanics::NormalForceFriction plates_;
  model::Expr w_small;
  thermal::ConditionalHeatPort heat_port_;
  mechanics::RelativeStates relative_states_;
  model::Expr lossPower, u, startForward, locked, stuck, tau0, tau0_max, free, sa;
};

}  // namespace causeway::components::rotational
