#pragma once
// Blocks.Continuous.LimPID: P, PI, PD or PID controller with limited output,
// anti-windup compensation and setpoint weighting (MSL 4.0). MSL builds it
// from blocks (addP, P, I, D, addPID, gainPID, limiter, addSat, gainTrack,
// addI); here the same equations are written directly, with the integrator
// state xi (MSL's I.y) and the derivative state xd (MSL's D.x).
//   connectors  u_s (RealInput, setpoint), u_m (RealInput, measurement),
//               y (RealOutput, limited actuator signal)
//   parameters  controllerType = 4     1 = P, 2 = PI, 3 = PD, 4 = PID (MSL's
//                                      SimpleController enumeration, in its order)
//               k            = 1       gain of the controller
//               Ti     [s]   = 0.5     time constant of the integrator
//               Td     [s]   = 0.1     time constant of the derivative block
//               yMax         = 1       upper limit of the output
//               yMin         = -yMax   lower limit of the output
//               wp           = 1       setpoint weight of the proportional block
//               wd           = 0       setpoint weight of the derivative block
//               Ni           = 0.9     Ni*Ti is the time constant of the anti-windup compensation
//               Nd           = 10      the higher Nd, the more ideal the derivative block
//               xi_start     = 0       initial value of the integrator output
//               xd_start     = 0       initial value of the derivative block's state
//               strict       = false   true: limiter with noEvent(..)
//   variables   controlError = u_s - u_m
//               xi (start xi_start, fixed), xd (start xd_start, fixed)
//               y_unlimited   the controller output before the limiter (MSL: limiter.u)
//   equations   with_I = controllerType is PI or PID;  with_D = PD or PID (and Td >= eps)
//               Tf = max(Td/Nd, 1e-14)                                   (MSL: D.T)
//               der(xi) = if with_I then (u_s - u_m + (y - y_unlimited)/(k*Ni))/Ti else 0
//               der(xd) = if with_D then (wd*u_s - u_m - xd)/Tf else 0
//               y_unlimited = k*(wp*u_s - u_m + (if with_I then xi else 0)
//                                + (if with_D then Td/Tf*(wd*u_s - u_m - xd) else 0))
//               y = smooth(0, if y_unlimited > yMax then yMax
//                             else if y_unlimited < yMin then yMin else y_unlimited)
// An unused state (xi without I, xd without D) stays at its start value.
// Both states start fixed, as MSL's default initType = InitialState. Not
// offered: initType, y_start, the feed-forward input (withFeedForward, kFF),
// homotopyType and the deprecated limitsAtInit.
#include "core/model/component.hpp"

namespace causeway::components::blocks {

class LimPID : public model::Component {
 public:
  LimPID();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr u_s, u_m, y;
  model::Expr controllerType, k, Ti, Td, yMax, yMin, wp, wd, Ni, Nd, xi_start, xd_start, strict;
  model::Expr controlError, xi, xd, y_unlimited;
};

}  // namespace causeway::components::blocks
