#pragma once
// Mechanics.Rotational.Components.Brake: brake based on Coulomb friction
// (MSL 4.0), with stick/slip by state events (housing_friction.hpp, friction_modes.hpp: MSL's
// Rotational.Interfaces.PartialFriction).
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               f_normalized (RealInput) normalized normal force 0..1;
//               support (Support), only if useSupport;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  mu_pos[:, 2] = [0, 0.5]  [w, mu] friction coefficient for w >= 0
//               smoothness = LinearSegments   interpolation in mu_pos (Blocks.Types.Smoothness)
//               peak               = 1     mu0_max = peak*mu_pos(0) (peak >= 1)
//               cgeo       [m]     = 1     geometry constant (N*(r_o + r_i)/2 for N plates)
//               fn_max     [N]     = 1     maximum normal force
//               w_small    [rad/s] = 1e10  (PartialFriction)
//               useSupport = false, useHeatPort = false
//   variables   phi [rad], w [rad/s], a [rad/s2], tau [N.m] brake friction torque,
//               mu friction coefficient, mu0 for w = 0, fn [N] normal force, lossPower [W];
//               PartialFriction's w_relfric, a_relfric, tau0, tau0_max, free, sa,
//               startForward, startBackward, locked, mode
//   equations   mu0 = mu_pos(0)
//               phi = flange_a.phi - phi_support;  flange_b.phi = flange_a.phi
//               w = der(phi);  a = der(w);  w_relfric = w;  a_relfric = a
//               flange_a.tau + flange_b.tau - tau = 0
//               fn = fn_max*f_normalized;  tau0 = mu0*cgeo*fn;  tau0_max = peak*tau0
//               free = fn <= 0
//               mu = if startForward or (not startBackward and pre(mode) == Forward)
//                    then mu_pos(w) else -mu_pos(-w)
//               tau = if locked then sa else if free then 0 else mu*cgeo*fn
//               lossPower = tau*w_relfric;  and PartialFriction's (friction_modes.hpp);
//               support.tau = -flange_a.tau - flange_b.tau (useSupport, else phi_support = 0);
//               heatPort.Q_flow = -lossPower (useHeatPort)
// mu_pos is interpolated with `smoothness` and extrapolated through its last
// two rows (MSL's ExternalCombiTable1D; normal_force_friction.hpp).
// A spinning shaft braked with f_normalized = 1 and a constant mu decelerates
// at mu*cgeo*fn_max/J and stops for good at J*w0/(mu*cgeo*fn_max)
// (as long as the other torques stay below peak*tau0).
#include "components/Mechanics/Common/housing_friction.hpp"
#include "components/Mechanics/Common/normal_force_friction.hpp"
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::components::rotational {

class Brake : public domains::rotational::PartialElementaryTwoFlangesAndSupport2 {
 public:
  Brake();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  mechanics::NormalForceFriction plates_;
  mechanics::HousingFriction<mechanics::RotationalHousing> shaft_;
  model::Expr phi, tau, w, a, lossPower;
};

}  // namespace causeway::components::rotational
