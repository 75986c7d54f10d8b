#pragma once
// Mechanics.Translational.Sources.QuadraticSpeedDependentForce: force quadratic
// in the speed of the flange (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b)
//   parameters  f_nominal [N]     = 1      nominal force (if negative, force is acting
//                                          as load in positive direction of motion)
//               ForceDirection    = true   same direction of force in both
//                                          directions of motion
//               v_nominal [m/s]   = 1      nominal speed
//               (MSL gives f_nominal and v_nominal no default)
//   variables   s [m], f [N] (PartialForce); v [m/s] = der(s)
//   equations   PartialForce, and  v = der(s);
//               f = -f_nominal*(v/v_nominal)^2                      if ForceDirection
//               f = -f_nominal*(if v >= 0 then 1 else -1)*(v/v_nominal)^2   otherwise
#include "domains/mechanics/translational/PartialForce.hpp"

namespace causeway::components::translational {

class QuadraticSpeedDependentForce : public domains::translational::PartialForce {
 public:
  QuadraticSpeedDependentForce();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr f_nominal, ForceDirection, v_nominal, v;
};

}  // namespace causeway::components::translational
