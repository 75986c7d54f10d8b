#pragma once
// Mechanics.Rotational.Sources.Speed: forced movement of a flange according to
// a reference angular velocity signal (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b); w_ref (Blocks.Interfaces.RealInput) [rad/s]
//   parameters  exact          = false   true: exact treatment, false: filtering
//                                        of the input signal (a literal: it selects
//                                        the equations)
//               f_crit [Hz]    = 50      critical frequency of the filter
//               w_crit [rad/s] = 2*pi*f_crit
//   variables   phi [rad] (start 0, fixed); w [rad/s]; a [rad/s2]
//   equations   phi = flange.phi;  w = der(phi), and
//     exact:    w = w_ref;  a = 0   (a is a dummy, as in MSL)
//     filtered: a = der(w);  a = (w_ref - w)*w_crit   (first order filter)
// MSL's initial equation w = w_ref of the filtered form is not stated: the
// start value of w (0) initializes the filter.
#include "domains/mechanics/rotational/PartialTorque.hpp"

namespace causeway::components::rotational {

class Speed : public domains::rotational::PartialElementaryOneFlangeAndSupport2 {
 public:
  Speed();
  void equations(model::Equations& eq) const override;

 private:
  const model::Parameter* exact_parameter;
  model::Expr f_crit, w_crit, phi, w, a, w_ref;
};

}  // namespace causeway::components::rotational
