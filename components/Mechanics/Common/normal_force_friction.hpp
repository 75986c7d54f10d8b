#pragma once
// The friction plates pressed together by a controlled normal force of MSL
// 4.0's Rotational.Components.Clutch, OneWayClutch and
// Translational.Components.Brake (rotational names; translational in brackets):
//   connector   f_normalized (RealInput)  normalized normal force 0..1
//   parameters  mu_pos[:, 2] = [0, 0.5]   [w, mu] ([v, mu]) sliding friction coefficient, w >= 0
//               smoothness = LinearSegments   interpolation in mu_pos (Blocks.Types.Smoothness)
//               peak = 1 (min 1)          mu0_max = peak*mu_pos(0)
//               cgeo = 1 (min 0)          geometry constant (N*(r_o + r_i)/2 for N interfaces)
//               fn_max [N] = 1 (min 0)    maximum normal force (MSL: start = 1)
//   variables   mu  friction coefficient;  fn [N] normal force;
//               mu0 friction coefficient at w = 0 (MSL: a final parameter)
//   equations   mu0 = mu_pos(0)   (equations() here; fn and the torque are the owner's)
//               mu = table_signs[2]*mu_pos(table_signs[1]*w)   (sliding_mu(), PartialFriction
//                 owners) with table_signs = {1, 1} if startForward, {s, -1} if
//                 startBackward, {1, 1} if pre(mode) == Forward, else {-1, -1};
//                 s = -1 for the brakes, +1 for Clutch (MSL's tables)
// mu_pos is extrapolated through its last two rows (MSL: Extrapolation.LastTwoPoints).
#include <string>

#include "components/Mechanics/Rotational/Components/friction_modes.hpp"
#include "components/Mechanics/Rotational/Components/sliding_characteristic.hpp"
#include "core/model/component.hpp"

namespace causeway::components::mechanics {

class NormalForceFriction {
 public:
  // `speed` names the argument of mu_pos in descriptions ("w_rel", "v"); `engaged` ends
  // the description of f_normalized ("clutch is engaged if > 0").
  NormalForceFriction(model::Component& owner, const std::string& speed, const std::string& unit,
                      const std::string& engaged);
  // Checks mu_pos and keeps it with its smoothness.
  void configure(const model::ParameterEvaluator& value, const SourceLocation& where);
  // Registers mu_pos as the model's interpolation `path`.mu_pos, states
  // mu0 = mu_pos(0) and returns the table for mu_pos_at().
  int equations(model::Equations& eq, const std::string& path) const;
  static model::Expr mu_pos_at(int table, const model::Expr& x);
  // MSL's mu from table_signs (above) for relative speed `w`.
  static model::Expr sliding_mu(int table, const FrictionModes& modes, const model::Expr& w,
                                double start_backward_sign);
  // The plates in a PartialFriction owner (Clutch, both Brakes): fn =
  // fn_max*f_normalized, tau0 = mu0*cgeo*fn, tau0_max = peak*tau0,
  // free = fn <= 0 and mu = sliding_mu(...). Returns the sliding torque
  // (force) mu*cgeo*fn.
  model::Expr pressed_plates(model::Equations& eq, int table, const FrictionModes& modes,
                             const model::Expr& w, double start_backward_sign) const;

  model::Expr smoothness, peak, cgeo, fn_max, mu, fn, mu0, f_normalized;

 private:
  model::ArrayParameter& mu_pos_;
  rotational::SlidingCharacteristic characteristic_;
};

}  // namespace causeway::components::mechanics
