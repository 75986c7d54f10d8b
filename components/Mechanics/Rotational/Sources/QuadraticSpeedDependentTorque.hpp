#pragma once
// Mechanics.Rotational.Sources.QuadraticSpeedDependentTorque: torque quadratic
// in the angular velocity of the flange (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b)
//   parameters  tau_nominal [N.m]   = 1      nominal torque (if negative, torque is
//                                            acting as load in positive direction
//                                            of rotation)
//               TorqueDirection     = true   same direction of torque in both
//                                            directions of rotation
//               w_nominal [rad/s]   = 1      nominal speed
//               (MSL gives tau_nominal and w_nominal no default)
//   variables   phi [rad] (PartialTorque); w [rad/s] = der(phi); tau [N.m] = -flange.tau
//   equations   PartialTorque, and  w = der(phi);  tau = -flange.tau;
//               tau = tau_nominal*(w/w_nominal)^2                      if TorqueDirection
//               tau = tau_nominal*(if w >= 0 then 1 else -1)*(w/w_nominal)^2   otherwise
#include "domains/mechanics/rotational/PartialTorque.hpp"

namespace causeway::components::rotational {

class QuadraticSpeedDependentTorque : public domains::rotational::PartialTorque {
 public:
  QuadraticSpeedDependentTorque();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr tau_nominal, TorqueDirection, w_nominal, w, tau;
};

}  // namespace causeway::components::rotational
