#pragma once
// Mechanics.Rotational.Sources.ConstantTorque: constant torque, not dependent
// on speed (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b)
//   parameters  tau_constant [N.m] = 1   constant torque (if negative, torque is
//                                        acting as load in positive direction of
//                                        rotation); MSL gives no default
//   variables   phi [rad] (PartialTorque); w [rad/s] = der(phi); tau [N.m] = -flange.tau
//   equations   PartialTorque, and  w = der(phi);  tau = -flange.tau;  tau = tau_constant
#include "domains/mechanics/rotational/PartialTorque.hpp"

namespace causeway::components::rotational {

class ConstantTorque : public domains::rotational::PartialTorque {
 public:
  ConstantTorque() {
    tau_constant = parameter("tau_constant", "N.m", 1.0,
                             "Constant torque (if negative, torque is acting as load in positive "
                             "direction of rotation)");
    w = variable(
        "w", "rad/s",
        {.description = "Angular velocity of flange with respect to support (= der(phi))"});
    tau = variable("tau", "N.m",
                   {.description = "Accelerating torque acting at flange (= -flange.tau)"});
  }
  void equations(model::Equations& eq) const override {
    PartialTorque::equations(eq);
    eq.add(w == der(phi));
    eq.add(tau == -flange.tau);
    eq.add(tau == tau_constant);
  }

 private:
  model::Expr tau_constant, w, tau;
};

}  // namespace causeway::components::rotational
