#pragma once
// Mechanics.Translational.Components.SupportFriction: Coulomb friction in
// the support (MSL 4.0), with stick/slip by state events (housing_friction.hpp,
// friction_modes.hpp: MSL's Translational.Interfaces.PartialFriction).
//   connectors  flange_a, flange_b (Flange_a, Flange_b);
//               support (Support), only if useSupport;
//               heatPort (Thermal HeatPort_a), only if useHeatPort
//   parameters  f_pos[:, 2] = [0, 1]  [v, f] sliding friction characteristic (v >= 0)
//               smoothness = LinearSegments   interpolation in f_pos (Blocks.Types.Smoothness)
//               peak = 1               static friction f0_max = peak*f_pos(0) (>= 1)
//               v_small [m/s] = 1e-3   (PartialFriction)
//               useSupport = false, useHeatPort = false
//   variables   s [m] (= flange_a.s - support.s), v [m/s], a [m/s2], f [N] friction force,
//               lossPower [W]; s_a, s_b [m] (PartialElementaryTwoFlangesAndSupport2);
//               PartialFriction's v_relfric, a_relfric, f0, f0_max, free, sa,
//               startForward, startBackward, locked, mode
//   equations   f0 = f_pos(0);  f0_max = peak*f0;  free = false
//               s = flange_a.s - s_support;  flange_a.s = flange_b.s
//               s_a = flange_a.s - s_support;  s_b = flange_b.s - s_support
//               v = der(s);  a = der(v);  v_relfric = v;  a_relfric = a
//               flange_a.f + flange_b.f - f = 0
//               f = if locked then sa
//                   else if startForward or (not startBackward and pre(mode) == Forward)
//                     then f_pos(v) else -f_pos(-v)
//               lossPower = f*v_relfric;  and PartialFriction's (friction_modes.hpp);
//               support.f = -flange_a.f - flange_b.f (useSupport, else s_support = 0);
//               heatPort.Q_flow = -lossPower (useHeatPort)
// f_pos is extrapolated through its last two rows (sliding_characteristic.hpp).
// With MSL's GenerateStribeckFrictionTable(F_prop, F_Coulomb, F_Stribeck, fexp, ...)
// as f_pos, a Mass on it behaves as a MassWithStopAndFriction away from its stops.
#include "components/Mechanics/Common/housing_friction.hpp"
#include "components/Mechanics/Rotational/Components/sliding_characteristic.hpp"
#include "domains/mechanics/translational/PartialCompliant.hpp"

namespace causeway::components::translational {

class SupportFriction : public domains::translational::PartialTwoFlanges {
 public:
  SupportFriction();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  const model::ArrayParameter& f_pos;
  model::Expr smoothness, peak;
  rotational::SlidingCharacteristic characteristic_;
  mechanics::HousingFriction<mechanics::TranslationalHousing> support_friction_;
  model::Expr s, f, v, a, lossPower;
};

}  // namespace causeway::components::translational
