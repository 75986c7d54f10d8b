#pragma once
// Blocks.Sources.KinematicPTP: move as fast as possible along a distance
// within given kinematic constraints (MSL 4.0), for one axis. As in MSL the
// output is the acceleration of the path; KinematicPTP2 also gives position
// and velocity.
//   connectors  y (RealOutput)  reference acceleration
//   parameters  deltaq    = 1   distance to move
//               qd_max    = 1   maximum velocity der(q) (> 0)
//               qdd_max   = 1   maximum acceleration der(qd) (> 0)
//               startTime [s] = 0   time instant at which the movement starts
//   equations   y = deltaq*sdd, sdd the path acceleration of kinematic_ptp.hpp:
//               sdd_max, 0, -sdd_max in the acceleration, constant-velocity and
//               deceleration phases, 0 before startTime and after the end.
// MSL's vector parameters (several axes moving synchronously) are not
// supported; the acceleration jumps at the phase boundaries, which the
// solver crosses without time events.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class KinematicPTP : public domains::blocks::SO {
 public:
  KinematicPTP();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr deltaq, qd_max, qdd_max, startTime;
};

}  // namespace causeway::components::blocks
