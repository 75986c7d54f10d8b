#pragma once
// Mechanics.Translational.Components.Brake: brake based on Coulomb friction
// (MSL 4.0), the translational mirror of Rotational.Components.Brake, with
// stick/slip by state events (housing_friction.hpp, friction_modes.hpp:
// MSL's Translational.Interfaces.PartialFriction).
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               f_normalized (RealInput) normalized normal force 0..1;
//               support (Support), only if useSupport;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  mu_pos[:, 2] = [0, 0.5]  [v, mu] friction coefficient for v >= 0
//               smoothness = LinearSegments   interpolation in mu_pos
//               peak = 1     mu0_max = peak*mu_pos(0) (peak >= 1)
//               cgeo = 1     geometry constant
//               fn_max [N] = 1   maximum normal force
//               v_small [m/s] = 1e-3  (PartialFriction)
//               useSupport = false, useHeatPort = false
//   variables   s [m], v [m/s], a [m/s2], f [N] brake friction force, mu, fn [N], mu0,
//               lossPower [W]; s_a, s_b [m] (PartialElementaryTwoFlangesAndSupport2);
//               PartialFriction's v_relfric, a_relfric, f0, f0_max, free, sa,
//               startForward, startBackward, locked, mode
//   equations   mu0 = mu_pos(0)
//               s = s_a = s_b: s = flange_a.s - s_support;  flange_b.s = flange_a.s
//               v = der(s);  a = der(v);  v_relfric = v;  a_relfric = a
//               flange_a.f + flange_b.f - f = 0
//               fn = fn_max*f_normalized;  f0 = mu0*cgeo*fn;  f0_max = peak*f0;  free = fn <= 0
//               mu = if startForward or (not startBackward and pre(mode) == Forward)
//                    then mu_pos(v) else -mu_pos(-v)
//               f = if locked then sa else if free then 0 else mu*cgeo*fn
//               lossPower = f*v_relfric;  and PartialFriction's (friction_modes.hpp);
//               support.f = -flange_a.f - flange_b.f (useSupport, else s_support = 0);
//               heatPort.Q_flow = -lossPower (useHeatPort)
// A mass m at v0 braked with f_normalized = 1 and a constant mu stops at
// t = m*v0/(mu*cgeo*fn_max) and stays (while the other forces stay below peak*f0).
#include "components/Mechanics/Common/housing_friction.hpp"
#include "components/Mechanics/Common/normal_force_friction.hpp"
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::components::translational {

class Brake : public domains::translational::PartialTwoFlanges {
 public:
  Brake();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  mechanics::NormalForceFriction plates_;
  mechanics::HousingFriction<mechanics::TranslationalHousing> housing_;
  model::Expr s, f, v, a, lossPower;
};

}  // namespace causeway::components::translational
