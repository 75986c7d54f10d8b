#pragma once
// Blocks.Sources.KinematicPTP2: move as fast as possible from a start to an
// end position within given kinematic constraints, with outputs q, qd =
// der(q), qdd = der(qd) (MSL 4.0), for one axis.
//   connectors  q, qd, qdd (RealOutput)  reference position, velocity, acceleration
//   parameters  q_begin   = 0   start position
//               q_end     = 1   end position
//               qd_max    = 1   maximum velocity der(q) (> 0)
//               qdd_max   = 1   maximum acceleration der(qd) (> 0)
//               startTime [s] = 0   time instant at which the movement starts
//   equations   with deltaq = q_end - q_begin and the path s(t) of kinematic_ptp.hpp:
//               q = q_begin + deltaq*s;  qd = deltaq*der(s);  qdd = deltaq*der(der(s))
// Not offered: MSL's Boolean outputs `moving` (no Boolean connectors yet),
// the output endTime, and vector parameters (several synchronized axes).
#include "core/model/component.hpp"

namespace causeway::components::blocks {

class KinematicPTP2 : public model::Component {
 public:
  KinematicPTP2();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr q, qd, qdd;
  model::Expr q_begin, q_end, qd_max, qdd_max, startTime;
};

}  // namespace causeway::components::blocks
