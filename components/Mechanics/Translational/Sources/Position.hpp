#pragma once
// Mechanics.Translational.Sources.Position: forced movement of a flange
// according to a reference position (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b); s_ref (Blocks.Interfaces.RealInput) [m]
//   parameters  exact          = false   true: exact treatment, false: filtering
//                                        of the input signal (a literal: it selects
//                                        the equations)
//               f_crit [Hz]    = 50      critical frequency of the filter
//               w_crit [rad/s] = 2*pi*f_crit
//   variables   s [m] (PartialElementaryOneFlangeAndSupport2); v [m/s] (start 0);
//               a [m/s2] (start 0)
//   equations   s = flange.s, and
//     exact:    s = s_ref;  v = 0;  a = 0   (v and a are dummies, as in MSL)
//     filtered: v = der(s);  a = der(v);
//               a = ((s_ref - s)*w_crit - af*v)*(w_crit/bf)
//               (second order Bessel filter, af = 1.3617, bf = 0.6180)
// MSL's initial equation s = s_ref of the filtered form is not stated: the
// start values of s and v (0) initialize the filter.
#include "domains/mechanics/translational/PartialForce.hpp"

namespace causeway::components::translational {

class Position : public domains::translational::PartialElementaryOneFlangeAndSupport2 {
 public:
  Position();
  void equations(model::Equations& eq) const override;

 private:
  const model::Parameter* exact_parameter;
  model::Expr f_crit, w_crit, v, a, s_ref;
};

}  // namespace causeway::components::translational
