#pragma once
// Mechanics.Translational.Sources.Speed: forced movement of a flange according
// to a reference speed (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b); v_ref (Blocks.Interfaces.RealInput) [m/s]
//   parameters  exact          = false   true: exact treatment, false: filtering
//                                        of the input signal (a literal: it selects
//                                        the equations)
//               f_crit [Hz]    = 50      critical frequency of the filter
//               w_crit [rad/s] = 2*pi*f_crit
//   variables   s [m] (start 0, fixed) (PartialElementaryOneFlangeAndSupport2);
//               v [m/s]; a [m/s2]
//   equations   s = flange.s;  v = der(s), and
//     exact:    v = v_ref;  a = 0   (a is a dummy, as in MSL)
//     filtered: a = der(v);  a = (v_ref - v)*w_crit   (first order filter)
// MSL's initial equation v = v_ref of the filtered form is not stated: the
// start value of v (0) initializes the filter.
#include "domains/mechanics/translational/PartialForce.hpp"

namespace causeway::components::translational {

class Speed : public domains::translational::PartialElementaryOneFlangeAndSupport2 {
 public:
  Speed();
  void equations(model::Equations& eq) const override;

 private:
  const model::Parameter* exact_parameter;
  model::Expr f_crit, w_crit, v, a, v_ref;
};

}  // namespace causeway::components::translational
